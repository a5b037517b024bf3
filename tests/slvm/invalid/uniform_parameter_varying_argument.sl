// expect-error: 13: uniform parameter 'x'
// expect-error: 14: uniform parameter 'c'
// A varying argument for a uniform parameter of a user function (passed by
// reference or not) is an error at the call; uniform arguments are fine,
// also under a varying condition.
float twice(uniform float x) { return 2 * x; }
void paint(output uniform color c; float k) { c = k; }

surface t()
{
    uniform color cu = 0;
    color cv = Cs;
    float b = twice(s);
    paint(cv, 1);
    paint(cu, twice(1));
    if (s > 0.5) b += twice(comp(cu, 0) + 1);
    Ci = b + cu + cv;
}

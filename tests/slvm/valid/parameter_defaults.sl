// Parameter defaults: constants, folded calls and constructors, space names,
// expressions of other parameters (slc --info prints each, see CMakeLists).
surface parameter_defaults(
    float angle = radians(30);
    point origin = point "world" (0, 0, 0);
    float twice = angle * 2;
    color tint = color (1, 0.5, 0.25) * 2;
    string map = concat("grid", ".tx");
    float weights[2] = {1, sin(0)};
    vector up = vector "object" (0, 1, 0);)
{
    Ci = tint * (angle + twice + xcomp(origin) + weights[0] + ycomp(up));
    printf("%s\n", map);
}

// expect-error: 20: undeclared
// #line renumbers the lines that follow, so the error below is reported
// on line 20 of this file.
surface t()
{
#line 19
    float a = 1;
    Ci = a * nosuch;
}

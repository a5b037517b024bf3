// expect-error: 9: format("%f", s)
// expect-error: 10: format("%g", t * 2)
// expect-error: 11: names[i]
// expect-error: 13: ? "a" : "b"
// A varying string built by an expression: the error names the expression.
surface t(string names[2] = {"a", "b"})
{
    float i = s > 0.5 ? 1 : 0;
    string name = format("%f", s);
    printf("%s\n", concat("x", format("%g", t * 2)));
    string elem = names[i];
    printf("%s %s\n", name, elem);
    string c = (s > 0.5) ? "a" : "b";
    printf("%s\n", c);
}

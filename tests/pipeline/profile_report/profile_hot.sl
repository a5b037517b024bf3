/* profile_hot: a surface whose most expensive line is known by construction,
   for tests/pipeline/profile_report.sh. The loop runs noise() 100 times per
   point on one line (marked HOT); every other line is a handful of cheap
   instructions. A comparison in a comment keeps its "<" for the escaping
   check: i < 100. */
surface profile_hot(float frequency = 4;)
{
    float sum = 0;
    float i;
    for (i = 0; i < 100; i += 1) {
        sum += float noise(P * frequency + vector(i, 0, 0)); /* HOT */
    }
    normal Nf = faceforward(normalize(N), I);
    Oi = Os;
    Ci = Os * Cs * (sum / 100) * (0.2 + diffuse(Nf));
}

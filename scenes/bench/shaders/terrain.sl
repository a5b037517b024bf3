/* terrain: fractal (sum of octaves of noise) displacement along the normal,
   for the displaced-landscape benchmark. The height is at most
   Km * (1 - 0.5^octaves) in shader space either way. */
displacement terrain(float Km = 0.3; float frequency = 1.5; float octaves = 5;)
{
    point Ps = transform("shader", P);
    point Pxy = point(xcomp(Ps), ycomp(Ps), 0);
    float height = 0;
    float amplitude = 0.5;
    float f = frequency;
    float i;
    for (i = 0; i < octaves; i += 1) {
        height += amplitude * (2 * float noise(Pxy * f) - 1);
        amplitude *= 0.5;
        f *= 2;
    }
    P += Km * height * normalize(N);
    N = calculatenormal(P);
}

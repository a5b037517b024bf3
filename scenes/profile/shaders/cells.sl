/* cells: leathery cells (distance to the two nearest of a jittered lattice
   of feature points, a dark seam where they are equally near) under a
   plastic-like highlight. Written in the style of library shaders, with the
   habits the shader profile's hints point at (see cells_tuned.sl for the
   same shader after following them, and the README's "The shader profile").
   Both render the same image. */
surface cells(float Ka = 1, Kd = 0.8, Ks = 0.35, roughness = 0.15;
              float frequency = 10;
              varying float jitter = 0.8;
              color cellcolor = color(0.55, 0.33, 0.18);
              color seamcolor = color(0.08, 0.04, 0.02);
              float seam = 0.06;
              float grainfreq = 40; float octaves = 5; float grainamp = 0.25;)
{
    point Ps = transform("shader", P) * frequency;
    varying float blur = 0.4 / frequency;
    float ss = xcomp(Ps), tt = ycomp(Ps);
    float cs = floor(ss), ct = floor(tt);
    float best = 4, second = 4;
    float i, j;
    for (i = -1; i <= 1; i += 1)
        for (j = -1; j <= 1; j += 1) {
            point cell = point(cs + i, ct + j, 0);
            point jit = point cellnoise(cell) - point(0.5, 0.5, 0.5);
            point fp = cell + point(0.5, 0.5, 0) + jitter * point(xcomp(jit), ycomp(jit), 0);
            float d = distance(fp, point(ss, tt, 0));
            if (d < best) {
                second = best;
                best = d;
            } else if (d < second) {
                second = d;
            }
        }
    float s = smoothstep(seam - blur, seam + blur, second - best);
    /* grain: fBm over the shading point, normalised by its amplitudes */
    varying float grain = 0, total = 0;
    varying float o;
    for (o = 0; o < octaves; o += 1) {
        point Pg = transform("shader", P) * grainfreq;
        float w = pow(0.6, o);
        grain += w * (2 * float noise(Pg * pow(2, o)) - 1);
        total += w;
    }
    grain /= total;
    color c = mix(seamcolor, cellcolor, s) * (1 + grainamp * grain);
    normal Nf = faceforward(normalize(N), I);
    color highlight = 0;
    illuminance (P, Nf, PI / 2) {
        vector V = -normalize(I);
        vector H = normalize(normalize(L) + V);
        highlight += Cl * pow(max(0, Nf . H), 1 / roughness);
    }
    Oi = Os;
    Ci = Os * (c * (Ka * ambient() + Kd * diffuse(Nf)) + Ks * s * highlight);
}

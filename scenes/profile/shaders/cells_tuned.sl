/* cells_tuned: cells.sl after following its profile's hints: blur, the
   grain loop's counter and its total uniform (they only ever receive
   uniform values), the shading point, cs + i and the grain's shader-space
   point computed once outside the loops that do not change them, and V
   once outside the illuminance loop. The same image. */
surface cells_tuned(float Ka = 1, Kd = 0.8, Ks = 0.35, roughness = 0.15;
                    float frequency = 10;
                    varying float jitter = 0.8;
                    color cellcolor = color(0.55, 0.33, 0.18);
                    color seamcolor = color(0.08, 0.04, 0.02);
                    float seam = 0.06;
                    float grainfreq = 40; float octaves = 5; float grainamp = 0.25;)
{
    point Ps = transform("shader", P) * frequency;
    uniform float blur = 0.4 / frequency;
    float ss = xcomp(Ps), tt = ycomp(Ps);
    float cs = floor(ss), ct = floor(tt);
    point here = point(ss, tt, 0);
    float best = 4, second = 4;
    float i, j;
    for (i = -1; i <= 1; i += 1) {
        float ci = cs + i;
        for (j = -1; j <= 1; j += 1) {
            point cell = point(ci, ct + j, 0);
            point jit = point cellnoise(cell) - point(0.5, 0.5, 0.5);
            point fp = cell + point(0.5, 0.5, 0) + jitter * point(xcomp(jit), ycomp(jit), 0);
            float d = distance(fp, here);
            if (d < best) {
                second = best;
                best = d;
            } else if (d < second) {
                second = d;
            }
        }
    }
    float s = smoothstep(seam - blur, seam + blur, second - best);
    /* grain: fBm over the shading point, normalised by its amplitudes */
    float grain = 0;
    uniform float total = 0;
    uniform float o;
    point Pg = transform("shader", P) * grainfreq;
    for (o = 0; o < octaves; o += 1) {
        float w = pow(0.6, o);
        grain += w * (2 * float noise(Pg * pow(2, o)) - 1);
        total += w;
    }
    grain /= total;
    color c = mix(seamcolor, cellcolor, s) * (1 + grainamp * grain);
    normal Nf = faceforward(normalize(N), I);
    color highlight = 0;
    vector V = -normalize(I);
    illuminance (P, Nf, PI / 2) {
        vector H = normalize(normalize(L) + V);
        highlight += Cl * pow(max(0, Nf . H), 1 / roughness);
    }
    Oi = Os;
    Ci = Os * (c * (Ka * ambient() + Kd * diffuse(Nf)) + Ks * s * highlight);
}

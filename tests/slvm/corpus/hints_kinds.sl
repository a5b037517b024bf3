surface t(float Kd = 1; varying float f = 0.3)
{
    float s = 0;
    varying float k = Kd * 0.5;
    uniform float i;
    for (i = 0; i < 8; i += 1) {
        float a = noise(P * 7);
        s += a * i + sin(k + i) + noise(f * 10 + i) + f * f;
    }
    if (u > 0.9) {
        float j = 0;
        while (j < 4) { s += s * 0.5 - s * s; j += 1; }
    }
    color c = 0;
    illuminance (P, N, PI) {
        normal Nn = normalize(N);
        c += Cl * abs(normalize(L) . Nn);
    }
    Ci = c * s;
}

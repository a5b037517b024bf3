/* Bumps along the surface's parameters, pushed out along the normal; the
   displacement of scene 4 of bench/peer (compiled by slc and by aqsl). */
displacement bumps(float Km = 0.05; float frequency = 8;)
{
  float height = Km * sin(frequency * 2 * PI * s) * sin(frequency * PI * t);
  P += height * normalize(N);
  N = calculatenormal(P);
}

/* painted_checker: paintedplastic with a procedural paint instead of a
   texture map (the default scene must not need a texture file): the
   diffuse colour alternates between Cs and `paint` in a checkerboard of
   `frequency` squares across s and t. */
surface painted_checker(float Ka = 1, Kd = .5, Ks = .5, roughness = .1;
                        color specularcolor = 1;
                        color paint = color(0.1, 0.25, 0.7);
                        float frequency = 8;)
{
    float check = mod(floor(s * frequency) + floor(t * frequency), 2);
    color base = mix(Cs, paint, check);
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    Oi = Os;
    Ci = Os * (base * (Ka * ambient() + Kd * diffuse(Nf))
               + specularcolor * Ks * specular(Nf, V, roughness));
}

/* gallery.h: what every gallery displacement shader shares.

   GalleryDisplace moves the surface point by `height` units of shader space
   along the normal and recomputes the normal from the moved points.
   With truedisp != 0 that is true displacement: P moves and
   N = calculatenormal(P), so the silhouette and the micropolygons move too
   (declare Attribute "displacementbound" "sphere" [max |height|]
   "coordinatesystem" ["shader"]). With truedisp == 0 it is bump mapping:
   N becomes the normal the displaced surface would have, and P stays where
   it was, so coverage and silhouette do not change.

   Heights are in shader space: the displacement along normalize(N) is
   divided by the length that unit normal has in shader space, so a shader
   scaled by Scale 2 before the Displacement call makes its bumps twice as
   high in camera space, as its pattern is twice as large. */

void GalleryDisplace(float height; float truedisp)
{
    extern point P;
    extern normal N;
    normal Nn = normalize(N);
    float shaderLength = length(vtransform("shader", vector Nn));
    point Pd = P + (height / shaderLength) * Nn;
    if (truedisp != 0) {
        P = Pd;
        N = calculatenormal(P);
    } else {
        N = calculatenormal(Pd);
    }
}

/* A smooth 0..1 pulse: 1 inside [a, b], 0 outside [a - fuzz, b + fuzz]. */
float GalleryPulse(float a, b, fuzz, x)
{
    return smoothstep(a - fuzz, a, x) - smoothstep(b, b + fuzz, x);
}

/* gallery_thinridges: a stress case of very narrow, high fins: ridges Km
   high (many times their width) at every `spacing` along shader-space x,
   each only about `width` wide. They test dicing (a micropolygon wider than
   a fin misses it or aliases), the normals of steep walls, and the bound.
   0 <= displacement <= Km. */
#include "gallery.h"

displacement gallery_thinridges(float Km = 0.15; float spacing = 0.25;
                                float width = 0.012; float truedisp = 1;)
{
    point Ps = transform("shader", P);
    float x = mod(xcomp(Ps) / spacing + 0.5, 1) - 0.5;   /* -0.5..0.5 around a ridge */
    float d = abs(x) * spacing / width;                 /* distance in fin widths */
    float h = exp(-4 * d * d);
    GalleryDisplace(Km * h, truedisp);
}

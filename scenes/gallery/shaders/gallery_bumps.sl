/* gallery_bumps: round bumps on a cubic lattice in shader space.
   Each lattice point carries a spherical cap of the given radius (in
   lattice cells); the height is Km at a cap's centre and 0 between caps,
   so |displacement| <= Km. */
#include "gallery.h"

displacement gallery_bumps(float Km = 0.05; float frequency = 5;
                           float radius = 0.4; float truedisp = 1;)
{
    point Ps = frequency * transform("shader", P);
    point centre = point(floor(xcomp(Ps) + 0.5), floor(ycomp(Ps) + 0.5), floor(zcomp(Ps) + 0.5));
    float d = distance(Ps, centre);
    float h = 0;
    if (d < radius)
        h = sqrt(radius * radius - d * d) / radius;
    GalleryDisplace(Km * h, truedisp);
}

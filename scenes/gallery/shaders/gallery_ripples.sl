/* gallery_ripples: concentric sine ripples around the shader-space z axis,
   fading with distance like a drop falling in water. The height is
   Km * sin(...) * fade, so |displacement| <= Km. */
#include "gallery.h"

displacement gallery_ripples(float Km = 0.04; float wavelength = 0.25;
                             float decay = 1.2; float truedisp = 1;)
{
    point Ps = transform("shader", P);
    float r = sqrt(xcomp(Ps) * xcomp(Ps) + ycomp(Ps) * ycomp(Ps));
    float h = sin(2 * PI * r / wavelength) * exp(-decay * r);
    GalleryDisplace(Km * h, truedisp);
}

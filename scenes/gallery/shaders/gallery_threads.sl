/* gallery_threads: a screw thread winding around the shader-space y axis,
   one pitch per turn, with a V profile (flat-topped by `flat`). The height
   runs from 0 in the root to Km on the crest: 0 <= displacement <= Km. */
#include "gallery.h"

displacement gallery_threads(float Km = 0.06; float pitch = 0.2;
                             float flat = 0.15; float truedisp = 1;)
{
    point Ps = transform("shader", P);
    float turn = atan(zcomp(Ps), xcomp(Ps)) / (2 * PI);
    float phase = mod(ycomp(Ps) / pitch + turn, 1);
    float v = abs(2 * phase - 1);            /* 0 at the crest, 1 at the root */
    float h = 1 - smoothstep(flat, 1, v);
    GalleryDisplace(Km * h, truedisp);
}

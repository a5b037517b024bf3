/* gallery_tiles: square tiles with bevelled edges projected along
   shader-space z: each tile is a raised plateau Km high whose edges slope
   down over `bevel` into a flat grout line: 0 <= displacement <= Km. */
#include "gallery.h"

displacement gallery_tiles(float Km = 0.03; float tilesize = 0.33;
                           float grout = 0.02; float bevel = 0.05;
                           float truedisp = 1;)
{
    point Ps = transform("shader", P);
    float ss = xcomp(Ps) / tilesize, tt = ycomp(Ps) / tilesize;
    ss -= floor(ss);
    tt -= floor(tt);
    /* distance, in tile units, from the nearest tile edge */
    float edge = min(min(ss, 1 - ss), min(tt, 1 - tt));
    float g = 0.5 * grout / tilesize, b = bevel / tilesize;
    float h = smoothstep(g, g + b, edge);
    GalleryDisplace(Km * h, truedisp);
}

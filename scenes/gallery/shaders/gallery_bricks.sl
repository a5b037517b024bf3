/* gallery_bricks: a running-bond brick wall projected along shader-space z.
   Bricks stand at height 0, the mortar joints are grooves Km deep with
   rounded shoulders: -Km <= displacement <= 0. */
#include "gallery.h"

displacement gallery_bricks(float Km = 0.04; float brickwidth = 0.5;
                            float brickheight = 0.2; float mortar = 0.03;
                            float truedisp = 1;)
{
    point Ps = transform("shader", P);
    float ss = xcomp(Ps) / brickwidth, tt = ycomp(Ps) / brickheight;
    float row = floor(tt);
    if (mod(row, 2) == 1)
        ss += 0.5;                           /* every other row is offset by half a brick */
    ss -= floor(ss);
    tt -= row;
    /* mortar half-widths in brick units, one for each direction */
    float ws = 0.5 * mortar / brickwidth, wt = 0.5 * mortar / brickheight;
    float inS = GalleryPulse(ws, 1 - ws, ws, ss);
    float inT = GalleryPulse(wt, 1 - wt, wt, tt);
    float brick = inS * inT;                 /* 1 on a brick face, 0 in a joint */
    GalleryDisplace(-Km * (1 - brick), truedisp);
}

/* gallery_terrain: fractal (fBm) terrain from shader-space noise, octaves
   summed with halving weights and normalised, then lifted into peaks:
   |displacement| <= Km. */
#include "gallery.h"

displacement gallery_terrain(float Km = 0.12; float frequency = 1.5;
                             float octaves = 6; float truedisp = 1;)
{
    point Ps = frequency * transform("shader", P);
    float sum = 0, amp = 1, total = 0;
    float octave;
    for (octave = 0; octave < octaves; octave += 1) {
        sum += amp * (2 * float noise(Ps) - 1);
        total += amp;
        amp *= 0.5;
        Ps *= 2.1;
    }
    float h = sum / total;                   /* in [-1, 1] */
    h = sign(h) * pow(abs(h), 0.8);          /* sharper ridges, still in [-1, 1] */
    GalleryDisplace(Km * h, truedisp);
}

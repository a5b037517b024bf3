/* gallery_dents: hammered-metal dents, turbulence of shader-space noise
   raised to a power so that only the deepest spots dent in. The surface
   moves inward only: -Km <= displacement <= 0. */
#include "gallery.h"

displacement gallery_dents(float Km = 0.05; float frequency = 3;
                           float sharpness = 3; float truedisp = 1;)
{
    point Ps = frequency * transform("shader", P);
    float turb = 0, amp = 1, total = 0;
    float octave;
    for (octave = 0; octave < 4; octave += 1) {
        turb += amp * abs(2 * float noise(Ps) - 1);
        total += amp;
        amp *= 0.5;
        Ps *= 2.03;
    }
    GalleryDisplace(-Km * pow(turb / total, sharpness), truedisp);
}

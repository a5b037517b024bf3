// Compiled by the slc_flags_* tests (tests/slvm/CMakeLists.txt): compiles only
// with -I naming valid/include (helpers.h is not next to this file) and
// -D KD=<value>.
#include "helpers.h"

surface flags()
{
    Oi = Os;
    Ci = Os * KD * helper_lambert(normalize(N), Cs);
}

#pragma once
// The light statements: illuminance loops over the grid's cached light
// results; illuminate and solar in light shaders record which points they
// reach and set L.

#include "slvm/vm/exec.h"

namespace slvm::vm {

/// Opens an illuminance loop at pc; false when no light has active points
/// (the body is then skipped).
bool BeginIlluminance(Exec& ex, int pc);
/// Moves an open illuminance loop to its next light; false (and the frame
/// closed) when none is left.
bool NextIlluminance(Exec& ex);
/// Opens an illuminate or solar body at pc; false when no point is inside.
bool BeginIlluminate(Exec& ex, int pc);
/// The direction from the surface towards light l at point i as seen
/// along axis (the illuminance axis, or N for diffuse() and specular()):
/// the light's own direction; for solar() with a cone, the direction of
/// the cone nearest the axis; for solar() without an axis, the axis.
Vec3 TowardsLight(const LightResult& l, int n, int i, Vec3 axis);
/// Reads the light's __category, __nondiffuse and __nonspecular after its run.
void FinishLightResult(ShadingGrid& grid, LightResult& light);

} // namespace slvm::vm

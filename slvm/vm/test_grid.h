#pragma once
// The synthetic grid of slshade (and of the interpreter's tests): W x H
// vertices, u fastest, P = (u, v, 1) in camera space, E the origin, I = P,
// N = Ng = (0, 0, -1), dPdu = (1,0,0), dPdv = (0,1,0), du = 1/(W-1) (1 when
// W = 1), dv likewise, Cs = Os = 1, time = 0.

#include "slvm/vm/shading_grid.h"

namespace slvm::vm {

/// Starts g as the slshade test grid of w x h vertices.
void SetupTestGrid(ShadingGrid& g, int w, int h);

} // namespace slvm::vm

#include "slvm/vm/derivatives.h"

#include <cmath>

namespace slvm::vm {

namespace {

// Difference of x[c] across the grid in one direction: stride between
// neighbours, index along the row and row length.
float Diff(const ValueView& x, int i, int c, int stride, int k, int len, float spacing) {
    if (!x.varying || len < 2 || spacing == 0) return 0;
    const float* p = x.f + c * x.compStride;
    float d;
    if (k == 0) d = p[i + stride] - p[i];
    else if (k == len - 1) d = p[i] - p[i - stride];
    else d = (p[i + stride] - p[i - stride]) * 0.5f;
    return d / spacing;
}

} // namespace

float SpacingU(const Exec& ex, int i) {
    const float* du = ex.grid.SpacingPlane(0);
    return du ? du[i] : 0;
}

float SpacingV(const Exec& ex, int i) {
    const float* dv = ex.grid.SpacingPlane(1);
    return dv ? dv[i] : 0;
}

float DerivU(const Exec& ex, const ValueView& x, int i, int c) {
    int nu = ex.grid.Nu();
    return Diff(x, i, c, 1, i % nu, nu, SpacingU(ex, i));
}

float DerivV(const Exec& ex, const ValueView& x, int i, int c) {
    int nu = ex.grid.Nu();
    return Diff(x, i, c, nu, i / nu, ex.grid.Nv(), SpacingV(ex, i));
}

} // namespace slvm::vm

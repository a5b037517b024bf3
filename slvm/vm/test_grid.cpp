#include "slvm/vm/test_grid.h"

namespace slvm::vm {

void SetupTestGrid(ShadingGrid& g, int w, int h) {
    g.Begin(w, h);
    int n = w * h;
    float* P = g.Global("P");
    float* N = g.Global("N");
    float* Ng = g.Global("Ng");
    float* I = g.Global("I");
    float* u = g.Global("u");
    float* v = g.Global("v");
    float* s = g.Global("s");
    float* t = g.Global("t");
    float* du = g.Global("du");
    float* dv = g.Global("dv");
    float* dPdu = g.Global("dPdu");
    float* dPdv = g.Global("dPdv");
    float* Cs = g.Global("Cs");
    float* Os = g.Global("Os");
    g.Global("E");
    g.Global("time");
    g.Global("Ci");
    g.Global("Oi");
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            int k = j * w + i;
            float uu = w > 1 ? float(i) / float(w - 1) : 0.0f;
            float vv = h > 1 ? float(j) / float(h - 1) : 0.0f;
            u[k] = s[k] = uu;
            v[k] = t[k] = vv;
            du[k] = w > 1 ? 1.0f / float(w - 1) : 1.0f;
            dv[k] = h > 1 ? 1.0f / float(h - 1) : 1.0f;
            P[k] = I[k] = uu;
            P[n + k] = I[n + k] = vv;
            P[2 * n + k] = I[2 * n + k] = 1;
            N[k] = Ng[k] = 0;
            N[n + k] = Ng[n + k] = 0;
            N[2 * n + k] = Ng[2 * n + k] = -1;
            dPdu[k] = 1;
            dPdu[n + k] = dPdu[2 * n + k] = 0;
            dPdv[n + k] = 1;
            dPdv[k] = dPdv[2 * n + k] = 0;
            for (int c = 0; c < 3; ++c) Cs[c * n + k] = Os[c * n + k] = 1;
        }
    // Du(P) ^ Dv(P) is (0,0,1) here; flip so calculatenormal agrees with N.
    g.options.flipNormals = true;
}

} // namespace slvm::vm

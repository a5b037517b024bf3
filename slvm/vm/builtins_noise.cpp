// noise, pnoise, cellnoise and random.

#include "slvm/vm/exec.h"
#include "slvm/vm/noise.h"

#include <cmath>

namespace slvm::vm {

namespace {

// Gathers the domain of a call: Form 0 "f", 1 "f f", 2 "p", 3 "p f".
template <int Form>
int Domain(const CallContext& c, int i, float* x) {
    switch (Form) {
    case 0: x[0] = Get(c.Arg(0), i); return 1;
    case 1: x[0] = Get(c.Arg(0), i); x[1] = Get(c.Arg(1), i); return 2;
    case 2: for (int k = 0; k < 3; ++k) x[k] = Get(c.Arg(0), i, k); return 3;
    default:
        for (int k = 0; k < 3; ++k) x[k] = Get(c.Arg(0), i, k);
        x[3] = Get(c.Arg(1), i);
        return 4;
    }
}

// Periods of pnoise after the domain arguments.
template <int Form>
void Periods(const CallContext& c, int i, int* p) {
    auto r = [](float f) { return std::isfinite(f) ? int(std::fmin(std::round(f), 1e9f)) : 0; };
    switch (Form) {
    case 0: p[0] = r(Get(c.Arg(1), i)); break;
    case 1: p[0] = r(Get(c.Arg(2), i)); p[1] = r(Get(c.Arg(3), i)); break;
    case 2: for (int k = 0; k < 3; ++k) p[k] = r(Get(c.Arg(1), i, k)); break;
    default:
        for (int k = 0; k < 3; ++k) p[k] = r(Get(c.Arg(2), i, k));
        p[3] = r(Get(c.Arg(3), i));
        break;
    }
}

template <int Form>
void Noise(CallContext& c) {
    const ValueView& d = *c.dest;
    int comps = d.type.Components();
    if (c.uniform) {
        float x[4];
        int dims = Domain<Form>(c, 0, x);
        for (int k = 0; k < comps; ++k) Ref(d, 0, k) = GradientNoise(x, dims, uint32_t(k) * 7919u + 17u);
        return;
    }
    // Four points at a time (GradientNoise4: the same values as one by one).
    int index[4];
    float x[4][4];
    int n = 0, dims = 1;
    auto flush = [&] {
        for (int lane = n; lane < 4; ++lane)
            for (int k = 0; k < dims; ++k) x[k][lane] = x[k][0];
        for (int k = 0; k < comps; ++k) {
            float v[4];
            GradientNoise4(x, dims, uint32_t(k) * 7919u + 17u, v);
            for (int lane = 0; lane < n; ++lane) Ref(d, index[lane], k) = v[lane];
        }
        n = 0;
    };
    c.ForEach([&](int i) {
        float p[4];
        dims = Domain<Form>(c, i, p);
        for (int k = 0; k < dims; ++k) x[k][n] = p[k];
        index[n++] = i;
        if (n == 4) flush();
    });
    if (n > 0) flush();
}

template <int Form>
void PNoise(CallContext& c) {
    const ValueView& d = *c.dest;
    int comps = d.type.Components();
    c.ForEach([&](int i) {
        float x[4];
        int p[4];
        int dims = Domain<Form>(c, i, x);
        Periods<Form>(c, i, p);
        for (int k = 0; k < comps; ++k) Ref(d, i, k) = GradientNoise(x, dims, uint32_t(k) * 7919u + 17u, p);
    });
}

template <int Form>
void Cell(CallContext& c) {
    const ValueView& d = *c.dest;
    int comps = d.type.Components();
    c.ForEach([&](int i) {
        float x[4];
        int dims = Domain<Form>(c, i, x);
        for (int k = 0; k < comps; ++k) Ref(d, i, k) = CellNoise(x, dims, uint32_t(k) * 104729u);
    });
}

// random(): a hash of the seed, the point (in the whole grid) and how many
// random values that point has drawn, so the SIMD and scalar paths agree.
void Random(CallContext& c) {
    const ValueView& d = *c.dest;
    int comps = d.type.Components();
    Exec& ex = c.ex;
    if (ex.randomCounters.size() != size_t(ex.n)) ex.randomCounters.assign(size_t(ex.n), 0);
    uint32_t seed = ex.grid.options.seed;
    c.ForEach([&](int i) {
        for (int k = 0; k < comps; ++k) {
            int32_t key[2] = {ex.grid.pointBase + i, int32_t(ex.randomCounters[size_t(i)]++)};
            Ref(d, i, k) = HashToUnit(HashInts(key, 2, seed));
        }
    });
}

} // namespace

void RegisterNoiseBuiltins(void (*add)(const char*, const char*, const char*, BuiltinFn)) {
    for (const char* r : {"f", "c", "p", "v"}) {
        add("noise", r, "f", Noise<0>);
        add("noise", r, "f f", Noise<1>);
        add("noise", r, "p", Noise<2>);
        add("noise", r, "p f", Noise<3>);
        add("pnoise", r, "f f", PNoise<0>);
        add("pnoise", r, "f f f f", PNoise<1>);
        add("pnoise", r, "p p", PNoise<2>);
        add("pnoise", r, "p f p f", PNoise<3>);
        add("cellnoise", r, "f", Cell<0>);
        add("cellnoise", r, "f f", Cell<1>);
        add("cellnoise", r, "p", Cell<2>);
        add("cellnoise", r, "p f", Cell<3>);
    }
    add("random", "f", "", Random);
    add("random", "c", "", Random);
    add("random", "p", "", Random);
}

} // namespace slvm::vm

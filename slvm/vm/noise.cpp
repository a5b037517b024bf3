#include "slvm/vm/noise.h"

#include <cmath>
#include <cstring>

namespace slvm::vm {

namespace {

// A 32-bit hash (avalanching) of one lane, or of four in a vector.
template <class Hash>
Hash Mix(Hash h) {
    h ^= h >> 16;
    h *= 0x7feb352dU;
    h ^= h >> 15;
    h *= 0x846ca68bU;
    h ^= h >> 16;
    return h;
}

// The start of a lattice hash chain for a seed.
uint32_t HashChainRoot(uint32_t seed) { return Mix(seed * 0x9e3779b9U + 0x632be5abU); }

// One link of a lattice hash chain: h extended by the coordinate c (as
// uint32_t), for one lane or four.
template <class Hash>
Hash HashStep(Hash h, Hash c) {
    return Mix(h ^ (c + 0x9e3779b9U + (h << 6) + (h >> 2)));
}

// The quintic fade, for one lane or four.
template <class Real>
Real Fade(Real t) {
    return t * t * t * (t * (t * 6 - 15) + 10);
}

// Scales gradient noise's typical range to about [-1, 1], by dimension.
const float kNoiseScale[5] = {0, 2.0f, 1.0f, 1.0f, 0.75f};

// The 3-D gradient directions (NoiseGradient).
const float kGradient3[16][3] = {{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1}, {-1, 0, 1},
                                 {1, 0, -1}, {-1, 0, -1}, {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1},
                                 {1, 1, 0}, {-1, 1, 0}, {0, -1, 1}, {0, -1, -1}};

} // namespace

float NoiseGradient(uint32_t h, const float* d, int dims) {
    switch (dims) {
    case 1: {
        float g = 1 + float(h & 7); // 1..8
        return ((h & 8) ? -g : g) * d[0] * (1.0f / 8.0f);
    }
    case 2: {
        static const float g2[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, 1}, {1, -1}, {-1, -1}};
        const float* g = g2[h & 7];
        return g[0] * d[0] + g[1] * d[1];
    }
    case 3: {
        const float* g = kGradient3[h & 15];
        return g[0] * d[0] + g[1] * d[1] + g[2] * d[2];
    }
    default: {
        // 32 directions: one coordinate zero, the other three +-1.
        int zero = int(h & 3);
        float r = 0;
        int bit = 2;
        for (int k = 0; k < 4; ++k) {
            if (k == zero) continue;
            r += ((h >> bit) & 1) ? -d[k] : d[k];
            ++bit;
        }
        return r;
    }
    }
}


uint32_t HashInts(const int32_t* v, int count, uint32_t seed) {
    uint32_t h = HashChainRoot(seed);
    for (int k = 0; k < count; ++k) h = HashStep(h, uint32_t(v[k]));
    return h;
}

float GradientNoise(const float* x, int dims, uint32_t seed, const int* period) {
    int32_t cell[4];
    float frac[4];
    for (int k = 0; k < dims; ++k) {
        float f = std::floor(x[k]);
        if (!std::isfinite(f)) f = 0;
        f = std::fmax(std::fmin(f, 1e9f), -1e9f);
        cell[k] = int32_t(f);
        frac[k] = std::isfinite(x[k]) ? x[k] - f : 0;
    }
    // Sum over the 2^dims corners with quintic fade weights. Each fade once
    // per dimension, and the corners' lattice hashes (HashInts of the
    // corner, a chain over the dimensions) level by level: corners that
    // agree in their first k coordinates share the chain's first k steps.
    float fade[4], weight[4][2];
    int32_t coord[4][2];
    for (int k = 0; k < dims; ++k) {
        fade[k] = Fade(frac[k]);
        weight[k][0] = 1 - fade[k];
        weight[k][1] = fade[k];
        for (int bit = 0; bit < 2; ++bit) {
            int32_t c = cell[k] + bit;
            if (period && period[k] >= 1) {
                c %= period[k];
                if (c < 0) c += period[k];
            }
            coord[k][bit] = c;
        }
    }
    uint32_t hash[16];
    hash[0] = HashChainRoot(seed);
    for (int k = 0, count = 1; k < dims; ++k, count *= 2) {
        // Corners 0 .. 2 count - 1 over the first k + 1 dimensions: corner
        // m + count * bit extends corner m (its first k bits) by bit.
        for (int m = count - 1; m >= 0; --m) {
            const uint32_t h = hash[m];
            for (int bit = 1; bit >= 0; --bit)
                hash[m + count * bit] = HashStep(h, uint32_t(coord[k][bit]));
        }
    }
    float total = 0;
    for (int corner = 0; corner < (1 << dims); ++corner) {
        float d[4];
        float w = 1;
        for (int k = 0; k < dims; ++k) {
            int bit = (corner >> k) & 1;
            d[k] = frac[k] - float(bit);
            w *= weight[k][bit];
        }
        if (w == 0) continue;
        total += w * NoiseGradient(hash[corner], d, dims);
    }
    // Scale the typical range to about [-1, 1], then map to [0, 1].
    float v = 0.5f + 0.5f * total * kNoiseScale[dims];
    return v < 0 ? 0.0f : (v > 1 ? 1.0f : v);
}

namespace {

typedef float F4 __attribute__((vector_size(16)));
typedef int32_t I4 __attribute__((vector_size(16)));
typedef uint32_t U4 __attribute__((vector_size(16)));

F4 Select(I4 mask, F4 a, F4 b) { return mask ? a : b; }

// std::floor lane by lane (the same value, -0 kept) without SSE4.1: below
// 2^23 in magnitude by truncation stepped down where it rose; at and above
// it (and for inf, NaN) a float is its own floor.
F4 Floor4(F4 x) {
    const I4 bits = reinterpret_cast<I4>(x) & 0x7fffffff;
    const I4 small = reinterpret_cast<F4>(bits) < 8388608.0f;
    const F4 xs = Select(small, x, F4{0, 0, 0, 0});
    F4 t = __builtin_convertvector(__builtin_convertvector(xs, I4), F4);
    t = Select(t > xs, t - 1.0f, t);
    t = Select(xs == 0.0f, x, t);
    return Select(small, t, x);
}

I4 Finite4(F4 x) { return (reinterpret_cast<I4>(x) & 0x7f800000) != 0x7f800000; }

} // namespace

// Built twice: for SSE4.1 (one instruction for a four-lane 32-bit multiply)
// and plain x86-64; integer and IEEE float operations alike, the same bits.
__attribute__((target_clones("sse4.1", "default")))
void GradientNoise4(const float (*x)[4], int dims, uint32_t seed, float* out) {
    // GradientNoise's steps, each on four lanes (see there).
    I4 cell[4];
    F4 frac[4], weight[4][2];
    U4 coord[4][2];
    for (int k = 0; k < dims; ++k) {
        F4 xk;
        std::memcpy(&xk, x[k], sizeof xk);
        F4 f = Floor4(xk);
        f = Select(Finite4(f), f, F4{0, 0, 0, 0});
        f = Select(f < 1e9f, f, F4{1e9f, 1e9f, 1e9f, 1e9f});
        f = Select(f > -1e9f, f, F4{-1e9f, -1e9f, -1e9f, -1e9f});
        cell[k] = __builtin_convertvector(f, I4);
        frac[k] = Select(Finite4(xk), xk - f, F4{0, 0, 0, 0});
        const F4 fade = Fade(frac[k]);
        weight[k][0] = 1 - fade;
        weight[k][1] = fade;
        coord[k][0] = reinterpret_cast<U4>(cell[k]);
        coord[k][1] = reinterpret_cast<U4>(cell[k] + 1);
    }
    U4 hash[16];
    const uint32_t h0 = HashChainRoot(seed);
    hash[0] = U4{h0, h0, h0, h0};
    for (int k = 0, count = 1; k < dims; ++k, count *= 2) {
        for (int m = count - 1; m >= 0; --m) {
            const U4 h = hash[m];
            for (int bit = 1; bit >= 0; --bit)
                hash[m + count * bit] = HashStep(h, coord[k][bit]);
        }
    }
    F4 total = {0, 0, 0, 0};
    for (int corner = 0; corner < (1 << dims); ++corner) {
        F4 d[4];
        F4 w = {1, 1, 1, 1};
        for (int k = 0; k < dims; ++k) {
            int bit = (corner >> k) & 1;
            d[k] = frac[k] - float(bit);
            w *= weight[k][bit];
        }
        F4 g;
        if (dims == 3) {
            // NoiseGradient's 3-D directions, gathered lane by lane.
            F4 g0, g1, g2;
            for (int lane = 0; lane < 4; ++lane) {
                const float* dir = kGradient3[hash[corner][lane] & 15];
                g0[lane] = dir[0];
                g1[lane] = dir[1];
                g2[lane] = dir[2];
            }
            g = g0 * d[0] + g1 * d[1] + g2 * d[2];
        } else {
            for (int lane = 0; lane < 4; ++lane) {
                float dl[4];
                for (int k = 0; k < dims; ++k) dl[k] = d[k][lane];
                g[lane] = NoiseGradient(hash[corner][lane], dl, dims);
            }
        }
        // GradientNoise skips a corner of weight 0: adding w g = +-0 to the
        // sum leaves every later value, and the result, as they are.
        total += w * g;
    }
    F4 v = 0.5f + 0.5f * total * kNoiseScale[dims];
    v = Select(v < 0, F4{0, 0, 0, 0}, Select(v > 1, F4{1, 1, 1, 1}, v));
    std::memcpy(out, &v, sizeof v);
}

float CellNoise(const float* x, int dims, uint32_t seed) {
    int32_t c[4];
    for (int k = 0; k < dims; ++k) {
        float f = std::floor(x[k]);
        if (!std::isfinite(f)) f = 0;
        c[k] = int32_t(std::fmax(std::fmin(f, 2e9f), -2e9f));
    }
    return HashToUnit(HashInts(c, dims, seed + 0x51ed27U));
}

} // namespace slvm::vm

#include "slvm/vm/noise.h"

#include <cmath>

namespace slvm::vm {

namespace {

uint32_t Mix(uint32_t h) {
    h ^= h >> 16;
    h *= 0x7feb352dU;
    h ^= h >> 15;
    h *= 0x846ca68bU;
    h ^= h >> 16;
    return h;
}

float Fade(float t) { return t * t * t * (t * (t * 6 - 15) + 10); }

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
        static const float g3[16][3] = {{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1}, {-1, 0, 1},
                                        {1, 0, -1}, {-1, 0, -1}, {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1},
                                        {1, 1, 0}, {-1, 1, 0}, {0, -1, 1}, {0, -1, -1}};
        const float* g = g3[h & 15];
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
    uint32_t h = Mix(seed * 0x9e3779b9U + 0x632be5abU);
    for (int k = 0; k < count; ++k) h = Mix(h ^ (uint32_t(v[k]) + 0x9e3779b9U + (h << 6) + (h >> 2)));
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
    hash[0] = Mix(seed * 0x9e3779b9U + 0x632be5abU);
    for (int k = 0, count = 1; k < dims; ++k, count *= 2) {
        // Corners 0 .. 2 count - 1 over the first k + 1 dimensions: corner
        // m + count * bit extends corner m (its first k bits) by bit.
        for (int m = count - 1; m >= 0; --m) {
            const uint32_t h = hash[m];
            for (int bit = 1; bit >= 0; --bit)
                hash[m + count * bit] = Mix(h ^ (uint32_t(coord[k][bit]) + 0x9e3779b9U + (h << 6) + (h >> 2)));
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
    static const float kScale[5] = {0, 2.0f, 1.0f, 1.0f, 0.75f};
    float v = 0.5f + 0.5f * total * kScale[dims];
    return v < 0 ? 0.0f : (v > 1 ? 1.0f : v);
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

#pragma once
// Deterministic lattice noises: gradient noise in 1-4 dimensions (values in
// [0, 1]), its periodic form, cell noise and hashing for random().

#include <cstdint>

namespace slvm::vm {

/// Gradient noise at x (dims 1..4 coordinates), in [0, 1]; seed selects an
/// independent noise (one per result component). period[k] >= 1 makes
/// dimension k periodic with that integer period (nullptr: none).
float GradientNoise(const float* x, int dims, uint32_t seed, const int* period = nullptr);
/// GradientNoise at four points at once, lane by lane the same arithmetic
/// (the same bits): x[k][lane] is coordinate k of point `lane`; no period.
void GradientNoise4(const float (*x)[4], int dims, uint32_t seed, float* out);
/// The gradient term of a lattice corner with hash h at offset d from it
/// (dims components): the dot product with a direction from a fixed set
/// (components in {-1, 0, 1}, not all zero; in 1-D a slope of 1/8 to 1).
float NoiseGradient(uint32_t h, const float* d, int dims);
/// A value in [0, 1) constant on each unit cell of the integer lattice.
float CellNoise(const float* x, int dims, uint32_t seed);
/// A 32-bit hash of a few integers.
uint32_t HashInts(const int32_t* v, int count, uint32_t seed);
/// A uniform value in [0, 1) from a hash.
inline float HashToUnit(uint32_t h) { return float(h >> 8) * (1.0f / 16777216.0f); }

} // namespace slvm::vm

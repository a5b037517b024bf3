#pragma once
// Helpers for the primitive tests: grid access and the analytic checks
// shared by several files; requests are built with tests/reyes/request_builder.h.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "primitives/primitive.h"
#include "rib/request.h"
#include "tests/reyes/request_builder.h"

namespace primitives::testing {

// The request builders live in one place.
using reyes::testing::DeclaredStringParam;
using reyes::testing::F;
using reyes::testing::I;
using reyes::testing::IA;
using reyes::testing::MakeRequest;
using reyes::testing::Param;
using reyes::testing::S;

/// Creates the primitive, failing the test on diagnostics.
inline std::unique_ptr<Primitive> Make(const rib::Request& r, const PrimitiveSetup& setup = {}) {
  rib::CollectingSink sink;
  std::unique_ptr<Primitive> prim = CreatePrimitive(r, setup, sink);
  for (const std::string& line : sink.lines) ADD_FAILURE() << line;
  EXPECT_TRUE(prim != nullptr);
  return prim;
}

/// Vertex i of a 3-plane field in double.
inline Vec3 At(const Grid& g, const std::vector<float>& field, int i) {
  return Vec3(g.Get3(field, i));
}

/// Every field, every variable.
inline GridFields AllFields() { return GridFields::All(); }

/// A rotating, translating, scaling camera transform for bound tests.
inline Matrix4 SomeCameraFromObject() {
  return Matrix4::Rotate(37.0, 1.0, 2.0, 0.5) * Matrix4::Scale(1.5, 0.75, 2.0) *
         Matrix4::Translate(0.3, -2.0, 7.0);
}

/// Splits the primitive once in direction d and returns the two halves.
inline std::vector<std::unique_ptr<Primitive>> SplitOnce(const Primitive& p, SplitDirection d) {
  std::vector<std::unique_ptr<Primitive>> out;
  p.Split(d, out);
  return out;
}

/// True when every value of every filled plane is finite.
inline bool AllFinite(const Grid& g) {
  for (const std::vector<float>* plane : {&g.P, &g.N, &g.Ng, &g.dPdu, &g.dPdv, &g.u, &g.v, &g.s, &g.t})
    for (float x : *plane)
      if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace primitives::testing

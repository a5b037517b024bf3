// Curves and Points as primitives: strips of one micropolygon across,
// splitting along v only, bounds that hold the ribbon, vertex and varying
// variables, non-finite widths (which RIB text cannot write, so only here),
// and points grids.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "glm/geometric.hpp"
#include "tests/primitives/test_util.h"

namespace primitives::testing {
namespace {

using rib::RequestId;

rib::Request Curve(std::vector<float> P, std::vector<rib::Parameter> extra = {}) {
  rib::ParamList params{Param("vertex point P", std::move(P))};
  for (auto& p : extra) params.push_back(std::move(p));
  return MakeRequest(RequestId::Curves, {S("cubic"), IA({4}), S("nonperiodic")}, std::move(params));
}

TEST(CurvesPrimitive, IsAStripAlongV) {
  auto prim = Make(Curve({0, 0, 5, 1, 1, 5, 2, -1, 5, 3, 0, 5}, {Param("constant float constantwidth", {0.2f})}));
  ASSERT_TRUE(prim);
  EXPECT_EQ(prim->FixedRateU(), 1);
  auto halves = SplitOnce(*prim, SplitDirection::U);  // asked across: still cut along v
  ASSERT_EQ(halves.size(), 2u);
  Grid a, b;
  halves[0]->Dice(1, 4, AllFields(), a);
  halves[1]->Dice(1, 4, AllFields(), b);
  // The halves meet at v = 0.5: their shared row is bit-identical.
  for (int i = 0; i <= 1; ++i) EXPECT_EQ(At(a, a.P, a.Index(i, 4)), At(b, b.P, b.Index(i, 0)));
  EXPECT_FLOAT_EQ(a.v[0], 0.0f);
  EXPECT_FLOAT_EQ(b.v[b.Index(0, 4)], 1.0f);
}

TEST(CurvesPrimitive, RibbonHasItsWidthAndFacesTheEye) {
  PrimitiveSetup setup;
  setup.orthographic = true;
  auto prim = Make(Curve({0, 0, 5, 1, 1, 5, 2, -1, 5, 3, 0, 5}, {Param("varying float width", {0.2f, 0.6f})}),
                   setup);
  Grid g;
  prim->Dice(1, 8, AllFields(), g);
  const Bound3 bound = prim->Bound();
  for (int j = 0; j <= 8; ++j) {
    const Vec3 a = At(g, g.P, g.Index(0, j)), b = At(g, g.P, g.Index(1, j));
    EXPECT_NEAR(glm::length(b - a), 0.2 + 0.4 * j / 8.0, 1e-5);
    EXPECT_NEAR(a.z, 5.0, 1e-6);  // across the view: in the plane z = 5
    EXPECT_LT(At(g, g.Ng, g.Index(0, j)).z, 0.0);  // towards the eye
    for (const Vec3& p : {a, b})
      for (int c = 0; c < 3; ++c) {
        EXPECT_GE(p[c], bound.min[c]);
        EXPECT_LE(p[c], bound.max[c]);
      }
  }
}

TEST(CurvesPrimitive, VertexAndVaryingVariables) {
  // Linear, 3 vertices: vertex k = 0, 10, 20 at v = 0, 0.5, 1; varying
  // (per segment end, here the same 3) likewise.
  auto prim = Make(MakeRequest(RequestId::Curves, {S("linear"), IA({3}), S("nonperiodic")},
                               {Param("vertex point P", {0, 0, 1, 1, 0, 1, 2, 0, 1}), Param("vertex float k", {0, 10, 20}),
                                Param("varying float q", {0, 1, 4}), Param("uniform float c", {7})}));
  Grid g;
  prim->Dice(1, 4, AllFields(), g);
  const reyes::GridVariable* k = g.FindVariable("k");
  const reyes::GridVariable* q = g.FindVariable("q");
  const reyes::GridVariable* c = g.FindVariable("c");
  ASSERT_TRUE(k && q && c);
  const int n = g.VertexCount();
  EXPECT_NEAR(k->Plane(0, n)[g.Index(1, 1)], 5.0f, 1e-5);
  EXPECT_NEAR(k->Plane(0, n)[g.Index(0, 3)], 15.0f, 1e-5);
  EXPECT_NEAR(q->Plane(0, n)[g.Index(0, 3)], 2.5f, 1e-5);
  EXPECT_NEAR(c->Plane(0, n)[0], 7.0f, 0.0f);
}

TEST(CurvesPrimitive, NonFiniteWidthIsALocatedError) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  for (float bad : {nan, inf, -1.0f, 1e38f}) {
    rib::CollectingSink sink;
    rib::Request r = Curve({0, 0, 5, 1, 1, 5, 2, -1, 5, 3, 0, 5}, {Param("varying float width", {0.2f, bad})});
    EXPECT_EQ(CreatePrimitive(r, PrimitiveSetup{}, sink), nullptr) << bad;
    ASSERT_FALSE(sink.lines.empty());
    EXPECT_NE(sink.lines[0].find("width value 1"), std::string::npos) << sink.lines[0];
    rib::CollectingSink pointsSink;
    rib::Request p = MakeRequest(RequestId::Points, {}, {Param("vertex point P", {0, 0, 1}), Param("constant float constantwidth", {bad})});
    EXPECT_EQ(CreatePrimitive(p, PrimitiveSetup{}, pointsSink), nullptr) << bad;
    EXPECT_FALSE(pointsSink.lines.empty());
  }
  rib::CollectingSink sink;
  EXPECT_EQ(CreatePrimitive(Curve({0, 0, 5, 1, nan, 5, 2, -1, 5, 3, 0, 5}), PrimitiveSetup{}, sink), nullptr);
  EXPECT_FALSE(sink.lines.empty());
}

TEST(PointsPrimitive, ChunksAreGridsOfPoints) {
  const int n = 10000;
  std::vector<float> P;
  for (int k = 0; k < n; ++k) {
    P.push_back(float(k % 100));
    P.push_back(float(k / 100));
    P.push_back(10.0f);
  }
  auto prim = Make(MakeRequest(RequestId::Points, {}, {Param("vertex point P", P), Param("constant float constantwidth", {0.5f})}));
  ASSERT_TRUE(prim);
  EXPECT_FALSE(prim->Diceable());
  // Split down to the chunks: every point exactly once.
  std::vector<std::unique_ptr<Primitive>> todo;
  prim->Split(SplitDirection::Auto, todo);
  int points = 0, chunks = 0;
  while (!todo.empty()) {
    auto p = std::move(todo.back());
    todo.pop_back();
    if (!p->Diceable()) {
      p->Split(SplitDirection::Auto, todo);
      continue;
    }
    int nu = 0, nv = -1;
    ASSERT_TRUE(p->FixedDice(&nu, &nv));
    EXPECT_EQ(nv, 0);
    Grid g;
    p->Dice(nu, nv, AllFields(), g);
    EXPECT_TRUE(g.points);
    EXPECT_EQ(g.VertexCount(), nu + 1);
    ASSERT_EQ(g.width.size(), size_t(nu + 1));
    EXPECT_FLOAT_EQ(g.width[0], 0.5f);
    // N towards the eye, dPdu ^ dPdv = N, unit lengths.
    const Vec3 N = At(g, g.N, 0), du = At(g, g.dPdu, 0), dv = At(g, g.dPdv, 0);
    EXPECT_NEAR(glm::dot(N, -At(g, g.P, 0) / glm::length(At(g, g.P, 0))), 1.0, 1e-6);
    EXPECT_NEAR(glm::length(glm::cross(du, dv) - N), 0.0, 1e-6);
    points += nu + 1;
    ++chunks;
  }
  EXPECT_EQ(points, n);
  EXPECT_EQ(chunks, 3);  // 4096 per chunk
}

}  // namespace
}  // namespace primitives::testing

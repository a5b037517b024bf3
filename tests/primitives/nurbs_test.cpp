// NuPatch and trim regions against closed forms and independent
// computations: the textbook Cox-de Boor recursion, the rational quadratic
// circle, the corner a double knot makes, crack-free splits, bounds, the
// storage classes, and the checks that reject bad input.

#include <cmath>

#include "glm/geometric.hpp"
#include "primitives/nurbs_basis.h"
#include "primitives/trim.h"
#include "test_util.h"

namespace primitives::testing {
namespace {

using reyes::testing::FA;
using rib::RequestId;

const double kHalfRoot2 = std::sqrt(0.5);

// The textbook recursion N_{i,0} = [t_i <= x < t_{i+1}], N_{i,p} = ... (0/0 = 0).
double CoxDeBoor(const std::vector<double>& t, int i, int p, double x) {
  if (p == 0) return t[i] <= x && x < t[i + 1] ? 1.0 : 0.0;
  double a = t[i + p] > t[i] ? (x - t[i]) / (t[i + p] - t[i]) * CoxDeBoor(t, i, p - 1, x) : 0.0;
  double b = t[i + p + 1] > t[i + 1] ? (t[i + p + 1] - x) / (t[i + p + 1] - t[i + 1]) * CoxDeBoor(t, i + 1, p - 1, x)
                                     : 0.0;
  return a + b;
}

TEST(NurbsBasis, MatchesTheRecursionSumsToOneAndDifferentiates) {
  // Order 4, non-uniform, a double interior knot and clamped ends.
  const std::vector<double> t{0, 0, 0, 0, 0.3, 0.5, 0.5, 1.2, 2, 2, 2, 2};
  const int p = 3, n = static_cast<int>(t.size()) - p - 1;
  for (int s = 0; s < 200; ++s) {
    const double x = 0.0049 + s * (1.99 / 200.0);
    const int m = FindSpan(t.data(), n, p, x);
    ASSERT_LE(t[m], x);
    ASSERT_LT(x, t[m + 1]);
    double N[kMaxNurbsOrder + 1], dN[kMaxNurbsOrder + 1];
    BasisFunctions(t.data(), m, p, x, N, dN);
    double sum = 0.0, dsum = 0.0;
    for (int r = 0; r <= p; ++r) {
      EXPECT_NEAR(N[r], CoxDeBoor(t, m - p + r, p, x), 1e-12) << x;
      const double h = 1e-6;
      const double central = (CoxDeBoor(t, m - p + r, p, x + h) - CoxDeBoor(t, m - p + r, p, x - h)) / (2 * h);
      EXPECT_NEAR(dN[r], central, 1e-5) << x;
      sum += N[r];
      dsum += dN[r];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_NEAR(dsum, 0.0, 1e-10);
  }
  // The end of the domain takes the last non-empty span.
  EXPECT_EQ(FindSpan(t.data(), n, p, 2.0), 7);
  // An empty span (0.5, 0.5) is never chosen.
  EXPECT_EQ(FindSpan(t.data(), n, p, 0.5), 6);
}

TEST(NurbsBasis, SpanBezierReproducesTheCurve) {
  const std::vector<double> t{0, 0, 0, 1, 2, 4, 4, 4};
  const int p = 2, n = 5;
  const reyes::Vec4 c[5] = {{0, 0, 0, 1}, {1, 2, 0, 1}, {3, -1, 0, 2}, {4, 1, 0, 1}, {6, 0, 0, 1}};
  const int m = FindSpan(t.data(), n, p, 1.5);
  reyes::Vec4 bez[3];
  SpanBezier(t.data(), m, p, c + (m - p), 1.2, 1.7, bez);
  for (double f : {0.0, 0.25, 0.5, 1.0}) {
    const double x = 1.2 + 0.5 * f;
    double N[kMaxNurbsOrder + 1];
    BasisFunctions(t.data(), m, p, x, N, nullptr);
    reyes::Vec4 direct = N[0] * c[m - 2] + N[1] * c[m - 1] + N[2] * c[m];
    reyes::Vec4 bernstein = (1 - f) * (1 - f) * bez[0] + 2 * f * (1 - f) * bez[1] + f * f * bez[2];
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(direct[k], bernstein[k], 1e-12);
  }
}

rib::Request NuPatchRequest(int nu, int uorder, std::vector<float> uknot, float umin, float umax, int nv, int vorder,
                            std::vector<float> vknot, float vmin, float vmax, std::vector<rib::Parameter> params) {
  return MakeRequest(RequestId::NuPatch,
                     {I(nu), I(uorder), FA(std::move(uknot)), F(umin), F(umax), I(nv), I(vorder), FA(std::move(vknot)),
                      F(vmin), F(vmax)},
                     std::move(params));
}

// The unit circle as a rational quadratic NURBS: 9 points (x, y, w).
struct CirclePoint {
  double x, y, w;
};
std::vector<CirclePoint> Circle() {
  const double s = kHalfRoot2;
  return {{1, 0, 1}, {1, 1, s}, {0, 1, 1}, {-1, 1, s}, {-1, 0, 1}, {-1, -1, s}, {0, -1, 1}, {1, -1, s}, {1, 0, 1}};
}
const std::vector<float> kCircleKnots{0, 0, 0, 0.25f, 0.25f, 0.5f, 0.5f, 0.75f, 0.75f, 1, 1, 1};

// A cylinder: the circle in u, z = 0 .. 2 in v (order 2).
rib::Request Cylinder(std::vector<rib::Parameter> extra = {}) {
  std::vector<float> pw;
  for (int j = 0; j < 2; ++j)
    for (const CirclePoint& c : Circle()) {
      pw.insert(pw.end(), {float(c.w * c.x), float(c.w * c.y), float(c.w * 2.0 * j), float(c.w)});
    }
  extra.insert(extra.begin(), Param("vertex hpoint Pw", pw));
  return NuPatchRequest(9, 3, kCircleKnots, 0, 1, 2, 2, {0, 0, 1, 1}, 0, 1, std::move(extra));
}

TEST(NuPatch, RationalCircleLiesOnTheCircleWithExactDerivatives) {
  auto prim = Make(Cylinder());
  ASSERT_TRUE(prim);
  Grid g;
  const int n = 2048;
  prim->Dice(n, 2, GridField::P | GridField::dPdu | GridField::dPdv | GridField::u | GridField::v, g);
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= n; ++i) {
      const int k = g.Index(i, j);
      const Vec3 P = At(g, g.P, k), dPdu = At(g, g.dPdu, k), dPdv = At(g, g.dPdv, k);
      EXPECT_NEAR(std::hypot(P.x, P.y), 1.0, 1e-6);
      EXPECT_NEAR(P.z, j, 1e-6);
      // The circle's tangent: perpendicular to the radius, in the plane.
      EXPECT_NEAR(glm::dot(Vec3(P.x, P.y, 0.0), dPdu) / glm::length(dPdu), 0.0, 1e-5);
      EXPECT_NEAR(dPdu.z, 0.0, 1e-6);
      EXPECT_NEAR(glm::length(dPdv - Vec3(0, 0, 2)), 0.0, 1e-6);
      EXPECT_FLOAT_EQ(g.u[k], float(i) / n);  // knot-space parameters
      if (i > 0 && i < n) {
        const Vec3 central = (At(g, g.P, k + 1) - At(g, g.P, k - 1)) * (n / 2.0);
        EXPECT_LT(glm::length(central - dPdu), 1e-3 * glm::length(dPdu)) << i;
      }
    }
  // Rational quadratic Bezier: C'(0) = 2 (w1 / w0) (P1 - P0) per unit of the
  // span's own parameter; a span is a quarter of [0, 1].
  const Vec3 start = At(g, g.dPdu, g.Index(0, 0));
  EXPECT_NEAR(start.x, 0.0, 1e-5);
  EXPECT_NEAR(start.y, 4.0 * 2.0 * kHalfRoot2, 1e-5);
}

TEST(NuPatch, VertexVariablesAreRationalLikeP) {
  // "Pref" holds the control points (x, y, z) of Pw: through the rational
  // basis it must land on P exactly.
  std::vector<float> pref;
  for (int j = 0; j < 2; ++j)
    for (const CirclePoint& c : Circle()) pref.insert(pref.end(), {float(c.x), float(c.y), float(2.0 * j)});
  auto prim = Make(Cylinder({Param("vertex point Pref", pref)}));
  ASSERT_TRUE(prim);
  Grid g;
  prim->Dice(64, 3, GridField::P | GridField::Variables, g);
  const reyes::GridVariable* var = g.FindVariable("Pref");
  ASSERT_TRUE(var);
  for (int k = 0; k < g.VertexCount(); ++k)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(var->Plane(c, g.VertexCount())[k], g.P[size_t(c) * g.VertexCount() + k], 1e-6);
}

TEST(NuPatch, DoubleKnotMakesACornerThroughItsControlPoint) {
  // Order 3 with the interior knot 1 doubled: C0 there, through P2. The net
  // runs straight along x to P2 = (2, 0), then straight up: two segments.
  const std::vector<float> P{0, 0, 0, 1, 0, 0, 2, 0, 0, 2, 1, 0, 2, 2, 0,   // v = 0
                             0, 0, 1, 1, 0, 1, 2, 0, 1, 2, 1, 1, 2, 2, 1};  // v = 1
  auto prim = Make(NuPatchRequest(5, 3, {0, 0, 0, 1, 1, 2, 2, 2}, 0, 2, 2, 2, {0, 0, 1, 1}, 0, 1,
                                  {Param("vertex point P", P)}));
  ASSERT_TRUE(prim);
  Grid g;
  const int n = 64;
  prim->Dice(n, 1, GridField::P | GridField::dPdu, g);
  for (int i = 0; i <= n; ++i) {
    const Vec3 p = At(g, g.P, g.Index(i, 0));
    const double u = 2.0 * i / n;
    if (u <= 1.0) {
      EXPECT_NEAR(p.y, 0.0, 1e-6) << u;
    }
    if (u >= 1.0) {
      EXPECT_NEAR(p.x, 2.0, 1e-6) << u;
    }
  }
  const Vec3 corner = At(g, g.P, g.Index(n / 2, 0));
  EXPECT_NEAR(glm::length(corner - Vec3(2, 0, 0)), 0.0, 1e-6);
  // The one-sided derivatives: 2 (P2 - P1) before the knot, 2 (P3 - P2) after
  // (the vertex at the knot is evaluated by the span that starts there).
  EXPECT_NEAR(glm::length(At(g, g.dPdu, g.Index(n / 2, 0)) - Vec3(0, 2, 0)), 0.0, 1e-6);
  EXPECT_NEAR(glm::length(At(g, g.dPdu, g.Index(n / 2 - 1, 0)) - Vec3(2, 0, 0)), 0.0, 1e-6);
}

// A flat order-2 patch of 3 x 2 points over x in [0, 2], y in [0, 1] (two
// segments in u, knots 0 0 1 2 2).
rib::Request TwoSegments(std::vector<rib::Parameter> extra) {
  extra.insert(extra.begin(), Param("vertex point P", {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0}));
  return NuPatchRequest(3, 2, {0, 0, 1, 2, 2}, 0, 2, 2, 2, {0, 0, 1, 1}, 0, 1, std::move(extra));
}

TEST(NuPatch, UniformVaryingAndDefaultST) {
  // uniform: one per segment (2 x 1); varying: one per segment corner (3 x 2).
  auto prim = Make(TwoSegments({Param("uniform float g", {10, 20}), Param("varying float f", {0, 1, 2, 3, 4, 5})}));
  ASSERT_TRUE(prim);
  std::vector<std::unique_ptr<Primitive>> halves = SplitOnce(*prim, SplitDirection::U);  // at the knot u = 1
  ASSERT_EQ(halves.size(), 2u);
  for (int h = 0; h < 2; ++h) {
    Grid g;
    GridFields fields = GridField::P | GridField::s | GridField::t | GridField::u | GridField::Variables;
    halves[h]->Dice(4, 4, fields, g);
    const reyes::GridVariable* gv = g.FindVariable("g");
    const reyes::GridVariable* fv = g.FindVariable("f");
    ASSERT_TRUE(gv && fv);
    for (int k = 0; k < g.VertexCount(); ++k) {
      EXPECT_EQ(gv->uniform ? gv->data[0] : gv->data[k], h == 0 ? 10.0f : 20.0f);
      const double x = g.P[k], y = g.P[g.VertexCount() + k];
      // f = x + 3 y: bilinear over the corners of each segment.
      EXPECT_NEAR(fv->data[k], x + 3.0 * y, 1e-6);
      // s, t default to the knot-space u, v.
      EXPECT_FLOAT_EQ(g.s[k], g.u[k]);
      EXPECT_NEAR(g.s[k], x, 1e-6);
      EXPECT_NEAR(g.t[k], y, 1e-6);
    }
  }
}

TEST(NuPatch, SplitsAtKnotsWithoutCracksAndBoundsShrink) {
  auto prim = Make(Cylinder());
  ASSERT_TRUE(prim);
  const Bound3 whole = prim->Bound();
  std::vector<std::unique_ptr<Primitive>> halves = SplitOnce(*prim, SplitDirection::U);
  ASSERT_EQ(halves.size(), 2u);
  // The first cut is the knot nearest the middle, u = 0.5.
  Grid a, b;
  halves[0]->Dice(8, 4, GridFields(GridField::P | GridField::u), a);
  halves[1]->Dice(8, 4, GridFields(GridField::P | GridField::u), b);
  EXPECT_EQ(a.u[a.Index(8, 0)], 0.5f);
  for (int j = 0; j <= 4; ++j)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(a.P[size_t(c) * a.VertexCount() + a.Index(8, j)], b.P[size_t(c) * b.VertexCount() + b.Index(0, j)]);
  // Bounds hold every point and shrink inside a span.
  std::vector<std::unique_ptr<Primitive>> quarter = SplitOnce(*halves[0], SplitDirection::U);
  std::vector<std::unique_ptr<Primitive>> eighth = SplitOnce(*quarter[0], SplitDirection::U);
  const Bound3 qb = quarter[0]->Bound(), eb = eighth[0]->Bound();
  EXPECT_LT(eb.max.y - eb.min.y, 0.75 * (qb.max.y - qb.min.y));
  for (const Primitive* piece : {prim.get(), halves[0].get(), quarter[0].get(), eighth[0].get(), eighth[1].get()}) {
    Grid g;
    piece->Dice(32, 2, GridFields(GridField::P), g);
    const Bound3 bound = piece->Bound();
    for (int k = 0; k < g.VertexCount(); ++k) {
      const Vec3 p = At(g, g.P, k);
      EXPECT_TRUE(p.x >= bound.min.x && p.x <= bound.max.x && p.y >= bound.min.y && p.y <= bound.max.y &&
                  p.z >= bound.min.z && p.z <= bound.max.z);
    }
  }
  EXPECT_GE(whole.max.x, 1.0);
}

std::string CreateError(const rib::Request& r) {
  rib::CollectingSink sink;
  std::unique_ptr<Primitive> prim = CreatePrimitive(r, PrimitiveSetup(), sink);
  EXPECT_FALSE(prim);
  return sink.lines.empty() ? std::string() : sink.lines.front();
}

TEST(NuPatch, BadInputIsReported) {
  const rib::Parameter P = Param("vertex point P", {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
  EXPECT_NE(CreateError(NuPatchRequest(2, 1, {0, 1}, 0, 1, 2, 2, {0, 0, 1, 1}, 0, 1, {P})).find("uorder must be 2"),
            std::string::npos);
  EXPECT_NE(CreateError(NuPatchRequest(2, 2, {0, 1, 0.5f, 1}, 0, 1, 2, 2, {0, 0, 1, 1}, 0, 1, {P})).find("decreasing"),
            std::string::npos);
  EXPECT_NE(CreateError(NuPatchRequest(2, 2, {0, 0, 1}, 0, 1, 2, 2, {0, 0, 1, 1}, 0, 1, {P})).find("uknot needs"),
            std::string::npos);
  EXPECT_NE(CreateError(NuPatchRequest(2, 2, {0, 0, NAN, 1}, 0, 1, 2, 2, {0, 0, 1, 1}, 0, 1, {P})).find("non-finite"),
            std::string::npos);
  EXPECT_NE(CreateError(NuPatchRequest(2, 2, {0, 0, 1, 1}, 0.8f, 0.2f, 2, 2, {0, 0, 1, 1}, 0, 1, {P})).find("below"),
            std::string::npos);
  EXPECT_NE(CreateError(NuPatchRequest(2, 2, {0, 0, 1, 1}, 0, 1, 2, 2, {0, 0, 1, 1}, 0, 1,
                                       {Param("vertex point P", {0, 0, 0, 1, 0, 0, 0, 1, 0})}))
                .find("needs 4 control points"),
            std::string::npos);
  EXPECT_NE(CreateError(NuPatchRequest(2, 2, {0, 0, 1, 1}, 0, 1, 2, 2, {0, 0, 1, 1}, 0, 1,
                                       {Param("vertex hpoint Pw", {0, 0, 0, 1, 1, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 1})}))
                .find("positive"),
            std::string::npos);
  EXPECT_NE(CreateError(NuPatchRequest(1000000, 2, {0, 0, 1, 1}, 0, 1, 1000000, 2, {0, 0, 1, 1}, 0, 1, {P})).find("knot"),
            std::string::npos);
}

// One loop: the circle of radius r about (cx, cy), as one rational quadratic curve.
reyes::TrimCurves CircleLoop(double cx, double cy, double r) {
  reyes::TrimCurves t;
  t.curvesPerLoop = {1};
  t.order = {3};
  t.knot = kCircleKnots;
  t.min = {0};
  t.max = {1};
  t.n = {9};
  for (const CirclePoint& c : Circle()) {
    t.u.push_back(float(c.w * (cx + r * c.x)));
    t.v.push_back(float(c.w * (cy + r * c.y)));
    t.w.push_back(float(c.w));
  }
  return t;
}

TEST(TrimRegion, CircleLoopInsideOutsideAndClassification) {
  reyes::TrimCurves loop = CircleLoop(0.5, 0.5, 0.3);
  std::string error;
  ASSERT_TRUE(TrimRegion::Check(loop, &error)) << error;
  auto region = TrimRegion::Build(loop, true, 1e-5);
  for (int a = 0; a < 360; a += 7) {
    const double c = std::cos(a * M_PI / 180), s = std::sin(a * M_PI / 180);
    EXPECT_TRUE(region->Inside(0.5 + 0.2995 * c, 0.5 + 0.2995 * s)) << a;
    EXPECT_FALSE(region->Inside(0.5 + 0.3005 * c, 0.5 + 0.3005 * s)) << a;
  }
  EXPECT_TRUE(region->Keeps(0.5f, 0.5f));
  EXPECT_FALSE(region->Keeps(0.05f, 0.05f));
  EXPECT_FALSE(TrimRegion::Build(loop, false, 1e-5)->Keeps(0.5f, 0.5f));
  EXPECT_EQ(region->Classify(0.45, 0.55, 0.45, 0.55), TrimRegion::Cover::Kept);
  EXPECT_EQ(region->Classify(0.0, 0.1, 0.0, 0.1), TrimRegion::Cover::Removed);
  EXPECT_EQ(region->Classify(0.7, 0.9, 0.4, 0.6), TrimRegion::Cover::Partial);
  EXPECT_EQ(region->Classify(0.0, 1.0, 0.0, 1.0), TrimRegion::Cover::Partial);
}

TEST(TrimRegion, ChecksRejectBadLoops) {
  std::string error;
  reyes::TrimCurves open = CircleLoop(0.5, 0.5, 0.3);
  open.max = {0.5f};  // half a circle: ends at the far side
  EXPECT_FALSE(TrimRegion::Check(open, &error));
  EXPECT_NE(error.find("not closed"), std::string::npos) << error;
  reyes::TrimCurves decreasing = CircleLoop(0.5, 0.5, 0.3);
  decreasing.knot[4] = 0.1f;
  EXPECT_FALSE(TrimRegion::Check(decreasing, &error));
  EXPECT_NE(error.find("decreasing"), std::string::npos) << error;
  reyes::TrimCurves counts = CircleLoop(0.5, 0.5, 0.3);
  counts.u.pop_back();
  EXPECT_FALSE(TrimRegion::Check(counts, &error));
  reyes::TrimCurves weight = CircleLoop(0.5, 0.5, 0.3);
  weight.w[2] = 0.0f;
  EXPECT_FALSE(TrimRegion::Check(weight, &error));
  reyes::TrimCurves nan = CircleLoop(0.5, 0.5, 0.3);
  nan.v[3] = NAN;
  EXPECT_FALSE(TrimRegion::Check(nan, &error));
  reyes::TrimCurves order = CircleLoop(0.5, 0.5, 0.3);
  order.order = {1};
  EXPECT_FALSE(TrimRegion::Check(order, &error));
  reyes::TrimCurves huge = CircleLoop(0.5, 0.5, 0.3);
  huge.n = {1000000000};
  EXPECT_FALSE(TrimRegion::Check(huge, &error));
}

}  // namespace
}  // namespace primitives::testing

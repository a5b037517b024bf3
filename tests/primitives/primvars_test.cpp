// Primitive variables of every storage class against hand-computed values,
// texture coordinates, colours, and parameter diagnostics.

#include "glm/geometric.hpp"
#include "primitives/basis.h"
#include "test_util.h"

namespace primitives::testing {
namespace {

using rib::RequestId;

rib::Request SphereWith(rib::ParamList params) {
  return MakeRequest(RequestId::Sphere, {F(1), F(-1), F(1), F(360)}, std::move(params));
}

double Bilinear(const float c[4], double u, double v) {
  return (1 - u) * (1 - v) * c[0] + u * (1 - v) * c[1] + (1 - u) * v * c[2] + u * v * c[3];
}

TEST(PrimVars, EveryClassOnAQuadric) {
  const float corners[4] = {1, 2, 3, 4};
  const float faceCorners[4] = {-1, 5, 7, 0.5f};
  auto prim = Make(SphereWith({Param("constant color c", {0.1f, 0.2f, 0.3f}),
                               Param("uniform float q", {9}),
                               Param("varying float a", {1, 2, 3, 4}),
                               Param("vertex float w", {1, 2, 3, 4}),
                               Param("facevarying float fv", {-1, 5, 7, 0.5f})}));
  Grid g;
  prim->Dice(4, 4, GridFields(GridField::u) | GridField::v | GridField::Variables, g);
  const reyes::GridVariable* c = g.FindVariable("c");
  const reyes::GridVariable* q = g.FindVariable("q");
  ASSERT_TRUE(c && q);
  EXPECT_TRUE(c->uniform);
  EXPECT_EQ(c->type, reyes::GridValueType::Color);
  EXPECT_EQ(c->data, (std::vector<float>{0.1f, 0.2f, 0.3f}));
  EXPECT_TRUE(q->uniform);
  EXPECT_EQ(q->data, std::vector<float>{9});
  for (const char* name : {"a", "w", "fv"}) {
    const reyes::GridVariable* var = g.FindVariable(name);
    ASSERT_TRUE(var) << name;
    EXPECT_FALSE(var->uniform);
    const float* values = std::string(name) == "fv" ? faceCorners : corners;
    for (int i = 0; i < g.VertexCount(); ++i)
      EXPECT_NEAR(var->data[i], Bilinear(values, g.u[i], g.v[i]), 1e-6) << name;
  }
}

TEST(PrimVars, VertexVariablesGoThroughTheBasis) {
  std::vector<float> P, h;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      P.insert(P.end(), {float(i), float(j), 0});
      h.push_back(float((i * 7 + j * 3) % 5));
    }
  auto prim = Make(MakeRequest(RequestId::Patch, {S("bicubic")},
                               {Param("vertex point P", P), Param("vertex float h", h)}));
  Grid g;
  prim->Dice(6, 6, GridFields(GridField::u) | GridField::v | GridField::Variables, g);
  const reyes::GridVariable* var = g.FindVariable("h");
  ASSERT_TRUE(var);
  for (int k = 0; k < g.VertexCount(); ++k) {
    double u = g.u[k], v = g.v[k];
    double bu[4] = {(1 - u) * (1 - u) * (1 - u), 3 * u * (1 - u) * (1 - u), 3 * u * u * (1 - u), u * u * u};
    double bv[4] = {(1 - v) * (1 - v) * (1 - v), 3 * v * (1 - v) * (1 - v), 3 * v * v * (1 - v), v * v * v};
    double expected = 0;
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) expected += bu[i] * bv[j] * h[j * 4 + i];
    EXPECT_NEAR(var->data[k], expected, 1e-5);
  }
}

TEST(PrimVars, PatchMeshUniformAndVaryingPerPatch) {
  // Bilinear 3 x 2 mesh: two patches along u.
  std::vector<float> P = {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0};
  auto prim = Make(MakeRequest(RequestId::PatchMesh,
                               {S("bilinear"), I(3), S("nonperiodic"), I(2), S("nonperiodic")},
                               {Param("vertex point P", P), Param("uniform float id", {4, 8}),
                                Param("varying float x", {0, 10, 20, 0, 10, 20}),
                                Param("facevarying float f", {1, 1, 1, 1, 2, 2, 3, 3})}));
  auto halves = SplitOnce(*prim, SplitDirection::U);
  for (int p = 0; p < 2; ++p) {
    Grid g;
    halves[p]->Dice(2, 2, GridFields(GridField::P) | GridField::u | GridField::Variables, g);
    EXPECT_EQ(g.FindVariable("id")->data[0], p == 0 ? 4.0f : 8.0f);
    EXPECT_TRUE(g.FindVariable("id")->uniform);
    for (int i = 0; i < g.VertexCount(); ++i) {
      EXPECT_NEAR(g.FindVariable("x")->data[i], 10.0 * At(g, g.P, i).x, 1e-5);
      EXPECT_NEAR(g.u[i], At(g, g.P, i).x / 2.0, 1e-6);  // u spans the whole mesh
    }
    // Facevarying of patch 1: 2 2 at v = 0 and 3 3 at v = 1.
    if (p == 1) {
      EXPECT_EQ(g.FindVariable("f")->data[g.Index(1, 0)], 2.0f);
      EXPECT_EQ(g.FindVariable("f")->data[g.Index(1, 2)], 3.0f);
    }
  }
}

TEST(PrimVars, TextureCoordinatesDefaultAndOverride) {
  PrimitiveSetup setup;
  setup.textureCoordinates = {0, 0, 2, 0, 0, 3, 2, 3};
  GridFields st = GridFields(GridField::s) | GridField::t | GridField::u | GridField::v;
  {
    auto prim = Make(SphereWith({}), setup);
    Grid g;
    prim->Dice(4, 4, st, g);
    for (int i = 0; i < g.VertexCount(); ++i) {
      EXPECT_NEAR(g.s[i], 2 * g.u[i], 1e-6);
      EXPECT_NEAR(g.t[i], 3 * g.v[i], 1e-6);
    }
  }
  {
    // "st" overrides TextureCoordinates.
    auto prim = Make(SphereWith({Param("varying float[2] st", {0, 0, 1, 0, 0, 1, 1, 1})}), setup);
    Grid g;
    prim->Dice(4, 4, st, g);
    for (int i = 0; i < g.VertexCount(); ++i) {
      EXPECT_NEAR(g.s[i], g.u[i], 1e-6);
      EXPECT_NEAR(g.t[i], g.v[i], 1e-6);
    }
  }
  {
    // "s" alone: t keeps its default.
    auto prim = Make(SphereWith({Param("constant float s", {0.25f})}), setup);
    Grid g;
    prim->Dice(4, 4, st, g);
    for (int i = 0; i < g.VertexCount(); ++i) {
      EXPECT_EQ(g.s[i], 0.25f);
      EXPECT_NEAR(g.t[i], 3 * g.v[i], 1e-6);
    }
  }
}

TEST(PrimVars, ColoursOverrideTheAttributes) {
  PrimitiveSetup setup;
  setup.color = Color(0.5f, 0.25f, 1.0f);
  setup.opacity = Color(0.75f);
  GridFields fields = GridFields(GridField::Cs) | GridField::Os | GridField::u | GridField::v;
  {
    auto prim = Make(SphereWith({}), setup);
    Grid g;
    prim->Dice(2, 2, fields, g);
    for (int i = 0; i < g.VertexCount(); ++i) {
      EXPECT_EQ(Vec3(g.Get3(g.Cs, i)), Vec3(setup.color));
      EXPECT_EQ(Vec3(g.Get3(g.Os, i)), Vec3(setup.opacity));
    }
  }
  {
    auto prim = Make(SphereWith({Param("varying color Cs", {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1})}), setup);
    Grid g;
    prim->Dice(2, 2, fields, g);
    for (int i = 0; i < g.VertexCount(); ++i) {
      double u = g.u[i], v = g.v[i];
      Vec3 expected = (1 - u) * (1 - v) * Vec3(1, 0, 0) + u * (1 - v) * Vec3(0, 1, 0) +
                      (1 - u) * v * Vec3(0, 0, 1) + u * v * Vec3(1, 1, 1);
      EXPECT_LT(glm::length(At(g, g.Cs, i) - expected), 1e-6);
      EXPECT_EQ(Vec3(g.Get3(g.Os, i)), Vec3(setup.opacity));
    }
  }
}

TEST(PrimVars, PointsVectorsAndNormalsReachCameraSpace) {
  PrimitiveSetup setup;
  setup.cameraFromObject = Matrix4::Scale(2, 1, 1) * Matrix4::Translate(0, 0, 5);
  auto prim = Make(SphereWith({Param("constant point ref", {1, 1, 1}), Param("constant vector dir", {1, 1, 1}),
                               Param("constant normal nn", {1, 1, 0}),
                               Param("varying normal N", {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1})}),
                   setup);
  Grid g;
  prim->Dice(2, 2, GridFields(GridField::N) | GridField::Variables, g);
  EXPECT_EQ(g.FindVariable("ref")->data, (std::vector<float>{2, 1, 6}));
  EXPECT_EQ(g.FindVariable("dir")->data, (std::vector<float>{2, 1, 1}));
  // Normals take the inverse transpose: (1,1,0) -> (0.5, 1, 0).
  std::vector<float> nn = g.FindVariable("nn")->data;
  EXPECT_NEAR(nn[0], 0.5, 1e-6);
  EXPECT_NEAR(nn[1], 1.0, 1e-6);
  // A user "N" becomes the shading normal, not a named variable.
  EXPECT_EQ(g.FindVariable("N"), nullptr);
  for (int i = 0; i < g.VertexCount(); ++i) EXPECT_EQ(Vec3(g.Get3(g.N, i)), Vec3(0, 0, 1));
}

TEST(PrimVars, StringsAndFilteredVariables) {
  auto prim = Make(SphereWith({DeclaredStringParam("constant string name", {"ball"}), Param("uniform float a", {1}),
                               Param("uniform float b", {2})}));
  GridFields fields(GridField::Variables);
  fields.variables = {"name", "b"};
  Grid g;
  prim->Dice(2, 2, fields, g);
  ASSERT_EQ(g.variables.size(), 2u);
  EXPECT_EQ(g.FindVariable("name")->strings, std::vector<std::string>{"ball"});
  EXPECT_EQ(g.FindVariable("a"), nullptr);
  EXPECT_NE(g.FindVariable("b"), nullptr);
}

TEST(PrimVars, BadParametersAreReported) {
  rib::CollectingSink sink;
  auto prim = CreatePrimitive(SphereWith({Param("varying float x", {1, 2, 3}),   // needs 4
                                          Param("uniform float st", {1}),        // st is float[2]
                                          Param("varying float Cs", {1, 2, 3, 4}),  // Cs is a color
                                          Param("varying float ok", {1, 2, 3, 4})}),
                              PrimitiveSetup{}, sink);
  ASSERT_NE(prim, nullptr);
  EXPECT_EQ(sink.ErrorCount(), 1);
  EXPECT_EQ(sink.WarningCount(), 2);
  Grid g;
  prim->Dice(2, 2, GridFields(GridField::Variables) | GridField::s, g);
  EXPECT_EQ(g.variables.size(), 1u);
  EXPECT_NE(g.FindVariable("ok"), nullptr);
}

TEST(PrimVars, OnlyRequestedFieldsAreFilled) {
  auto prim = Make(SphereWith({Param("varying float a", {1, 2, 3, 4})}));
  Grid g;
  prim->Dice(3, 5, GridFields(GridField::P), g);
  EXPECT_EQ(g.present, static_cast<uint32_t>(GridField::P));
  EXPECT_EQ(g.P.size(), 3u * 4 * 6);
  EXPECT_TRUE(g.N.empty() && g.Ng.empty() && g.s.empty() && g.Cs.empty() && g.u.empty());
  EXPECT_TRUE(g.variables.empty());
}

TEST(PrimVars, MirroredTransformFlipsTheCrossProduct) {
  // A handedness-reversing transform turns dPdu ^ dPdv inward; the flip
  // flag (reyes::FlipsCameraSpaceNormals sets it for "outside" under a
  // mirror) turns it back out.
  PrimitiveSetup setup;
  setup.cameraFromObject = Matrix4::Scale(-1, 1, 1);
  GridFields fields = GridFields(GridField::P) | GridField::Ng;
  Grid g;
  Make(SphereWith({}), setup)->Dice(4, 4, fields, g);
  EXPECT_LT(glm::dot(At(g, g.Ng, g.Index(1, 2)), At(g, g.P, g.Index(1, 2))), 0.0);
  setup.flipNormals = true;
  Make(SphereWith({}), setup)->Dice(4, 4, fields, g);
  EXPECT_GT(glm::dot(At(g, g.Ng, g.Index(1, 2)), At(g, g.P, g.Index(1, 2))), 0.0);
}

}  // namespace
}  // namespace primitives::testing

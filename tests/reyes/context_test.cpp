// The graphics state: stacks, scene records, instancing, motion and misuse.

#include "reyes/context.h"

#include <gtest/gtest.h>

#include "tests/reyes/request_builder.h"

namespace reyes {
namespace {

using testing::F;
using testing::FA;
using testing::FloatParam;
using testing::Harness;
using testing::I;
using testing::IA;
using testing::S;

void ExpectNear(const Vec3& actual, const Vec3& expected, double eps = 1e-12) {
  EXPECT_NEAR(actual.x, expected.x, eps);
  EXPECT_NEAR(actual.y, expected.y, eps);
  EXPECT_NEAR(actual.z, expected.z, eps);
}

/// True when `line` begins with "test.rib:<n>: error:".
bool IsErrorAt(const std::string& line, int n) {
  return line.rfind("test.rib:" + std::to_string(n) + ": error:", 0) == 0;
}

void Sphere(Harness& h, int line = 0) {
  h.Do("Sphere", {F(1), F(-1), F(1), F(360)}, {}, line);
}

TEST(Context, AttributeBlockRestoresAttributesAndTransform) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("Color", {FA({1, 0, 0})});
  h.Do("AttributeBegin");
  h.Do("Color", {FA({0, 1, 0})});
  h.Do("Translate", {F(1), F(2), F(3)});
  EXPECT_EQ(h.context.CurrentAttributes().color, Color(0, 1, 0));
  h.Do("AttributeEnd");
  EXPECT_EQ(h.context.CurrentAttributes().color, Color(1, 0, 0));
  EXPECT_TRUE(h.context.CurrentTransform().First().IsIdentity());
  EXPECT_TRUE(h.sink.lines.empty());
}

TEST(Context, SolidBlockSavesAttributes) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("SolidBegin", {S("union")});
  EXPECT_EQ(h.context.CurrentAttributes().solidOperation, "union");
  h.Do("Color", {FA({0, 1, 0})});
  h.Do("SolidBegin", {S("primitive")});
  Sphere(h);
  h.Do("SolidEnd");
  EXPECT_EQ(h.context.CurrentAttributes().solidOperation, "union");
  h.Do("SolidEnd");
  EXPECT_EQ(h.context.CurrentAttributes().solidOperation, "");
  EXPECT_EQ(h.context.CurrentAttributes().color, Color(1));
  h.Do("SolidEnd", {}, {}, 30);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 30));
  h.Do("WorldEnd");
  EXPECT_EQ(h.scenes.at(0)->primitives.at(0).attributes->solidOperation, "primitive");
}

TEST(Context, TransformBlockRestoresOnlyTheTransform) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("TransformBegin");
  h.Do("Scale", {F(2), F(2), F(2)});
  h.Do("ShadingRate", {F(4)});
  h.Do("TransformEnd");
  EXPECT_TRUE(h.context.CurrentTransform().First().IsIdentity());
  EXPECT_EQ(h.context.CurrentAttributes().shadingRate, 4.0f);
}

TEST(Context, TransformsPreMultiply) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("Translate", {F(1), F(0), F(0)});
  h.Do("Scale", {F(2), F(2), F(2)});
  // CTM = Scale · Translate: the object point (1,0,0) scales to (2,0,0), then moves to (3,0,0).
  ExpectNear(h.context.CurrentTransform().First().TransformPoint(Vec3(1, 0, 0)), Vec3(3, 0, 0));
  h.Do("ConcatTransform", {FA({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 5, 0, 1})});
  // Then (1,0,0) -> (1,5,0) -> (2,10,0) -> (3,10,0).
  ExpectNear(h.context.CurrentTransform().First().TransformPoint(Vec3(1, 0, 0)),
             Vec3(3, 10, 0));
}

TEST(Context, IdentityAndTransformInsideTheWorldAreWorldRelative) {
  Harness h;
  h.Do("Translate", {F(0), F(0), F(10)});
  h.Do("WorldBegin");
  h.Do("Rotate", {F(45), F(1), F(0), F(0)});
  h.Do("Identity");
  ExpectNear(h.context.CurrentTransform().First().TransformPoint(Vec3(0, 0, 0)), Vec3(0, 0, 10));
  h.Do("Transform", {FA({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1})});
  ExpectNear(h.context.CurrentTransform().First().TransformPoint(Vec3(0, 0, 0)), Vec3(1, 0, 10));
  h.Do("CoordSysTransform", {S("camera")});
  EXPECT_TRUE(h.context.CurrentTransform().First().IsIdentity());
  h.Do("CoordSysTransform", {S("world")});
  ExpectNear(h.context.CurrentTransform().First().TransformPoint(Vec3(0, 0, 0)), Vec3(0, 0, 10));
}

TEST(Context, GeometryIsRecordedWithFrozenAttributesAndTransform) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("Color", {FA({0.5f, 0.5f, 0.5f})});
  h.Do("Translate", {F(0), F(0), F(5)});
  Sphere(h);
  h.Do("Color", {FA({1, 0, 0})});
  Sphere(h);
  h.Do("WorldEnd");
  ASSERT_EQ(h.scenes.size(), 1u);
  const Scene& s = *h.scenes[0];
  ASSERT_EQ(s.primitives.size(), 2u);
  EXPECT_EQ(s.primitives[0].Kind(), rib::RequestId::Sphere);
  EXPECT_EQ(s.primitives[0].Request().F(0), 1.0f);
  EXPECT_EQ(s.primitives[0].attributes->color, Color(0.5f));
  EXPECT_EQ(s.primitives[1].attributes->color, Color(1, 0, 0));
  ExpectNear(s.primitives[0].cameraFromObject.First().TransformPoint(Vec3(0, 0, 0)),
             Vec3(0, 0, 5));
  EXPECT_FALSE(s.primitives[0].IsDeforming());
}

TEST(Context, SceneSummaryCountsPrimitivesByKind) {
  Harness h;
  h.Do("WorldBegin");
  Sphere(h);
  Sphere(h);
  h.Do("Disk", {F(0), F(1), F(360)});
  h.Do("WorldEnd");
  std::string summary = SceneSummary(*h.scenes.at(0));
  EXPECT_NE(summary.find("640x480"), std::string::npos) << summary;
  EXPECT_NE(summary.find("3 primitive(s): Disk 1, Sphere 2"), std::string::npos) << summary;
}

TEST(Context, UnchangedAttributesAreShared) {
  Harness h;
  h.Do("WorldBegin");
  Sphere(h);
  h.Do("Translate", {F(1), F(0), F(0)});
  Sphere(h);
  h.Do("WorldEnd");
  const Scene& s = *h.scenes.at(0);
  EXPECT_EQ(s.primitives[0].attributes.get(), s.primitives[1].attributes.get());
}

TEST(Context, ShaderSpaceIsTheTransformAtTheCall) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("Translate", {F(0), F(3), F(0)});
  h.Do("Surface", {S("plastic")}, {FloatParam("Kd", {0.8f})});
  h.Do("Translate", {F(1), F(0), F(0)});
  Sphere(h);
  h.Do("WorldEnd");
  const Primitive& p = h.scenes.at(0)->primitives.at(0);
  ASSERT_TRUE(p.attributes->surface);
  EXPECT_EQ(p.attributes->surface->name, "plastic");
  ASSERT_EQ(p.attributes->surface->params.size(), 1u);
  ExpectNear(p.attributes->surface->cameraFromShader.TransformPoint(Vec3(0, 0, 0)),
             Vec3(0, 3, 0));
  ExpectNear(p.cameraFromObject.First().TransformPoint(Vec3(0, 0, 0)), Vec3(1, 3, 0));
}

TEST(Context, LightsAndIlluminate) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("LightSource", {S("pointlight"), I(1)});
  h.Do("AttributeBegin");
  h.Do("LightSource", {S("spotlight"), S("key")});
  h.Do("Illuminate", {I(1), I(0)});
  Sphere(h);
  h.Do("AttributeEnd");
  Sphere(h);
  h.Do("Illuminate", {S("key"), I(1)});
  Sphere(h);
  h.Do("Illuminate", {I(9), I(1)}, {}, 40);
  h.Do("WorldEnd");
  const Scene& s = *h.scenes.at(0);
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].handle, "1");
  EXPECT_EQ(s.lights[1].handle, "key");
  EXPECT_EQ(s.primitives[0].attributes->lights, (std::vector<int>{1}));
  EXPECT_EQ(s.primitives[1].attributes->lights, (std::vector<int>{0}));
  EXPECT_EQ(s.primitives[2].attributes->lights, (std::vector<int>{0, 1}));
  ASSERT_EQ(h.sink.ErrorCount(), 1);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 40)) << h.LastLine();
}

TEST(Context, AreaLightGeometryIsTagged) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("AttributeBegin");
  h.Do("AreaLightSource", {S("arealight"), I(3)});
  Sphere(h);
  h.Do("AttributeEnd");
  Sphere(h);
  h.Do("WorldEnd");
  const Scene& s = *h.scenes.at(0);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_TRUE(s.lights[0].isArea);
  EXPECT_EQ(s.primitives[0].attributes->areaLight, 0);
  EXPECT_EQ(s.primitives[1].attributes->areaLight, -1);
}

TEST(Context, ObjectInstanceReplaysWithCurrentState) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("ObjectBegin", {I(1)});
  Sphere(h);
  h.Do("Translate", {F(0), F(1), F(0)});
  Sphere(h);
  h.Do("ObjectEnd");
  EXPECT_TRUE(h.sink.lines.empty());
  h.Do("Color", {FA({0, 0, 1})});
  h.Do("Translate", {F(5), F(0), F(0)});
  h.Do("ObjectInstance", {I(1)});
  h.Do("Translate", {F(5), F(0), F(0)});
  h.Do("ObjectInstance", {I(1)});
  // The instance's own transform does not leak out.
  ExpectNear(h.context.CurrentTransform().First().TransformPoint(Vec3(0, 0, 0)), Vec3(10, 0, 0));
  h.Do("ObjectInstance", {S("missing")}, {}, 77);
  h.Do("WorldEnd");
  const Scene& s = *h.scenes.at(0);
  ASSERT_EQ(s.primitives.size(), 4u);
  ExpectNear(s.primitives[0].cameraFromObject.First().TransformPoint(Vec3(0, 0, 0)),
             Vec3(5, 0, 0));
  ExpectNear(s.primitives[1].cameraFromObject.First().TransformPoint(Vec3(0, 0, 0)),
             Vec3(5, 1, 0));
  ExpectNear(s.primitives[3].cameraFromObject.First().TransformPoint(Vec3(0, 0, 0)),
             Vec3(10, 1, 0));
  EXPECT_EQ(s.primitives[2].attributes->color, Color(0, 0, 1));
  // Instances share the recorded request.
  EXPECT_EQ(s.primitives[0].keys[0].get(), s.primitives[2].keys[0].get());
  ASSERT_EQ(h.sink.ErrorCount(), 1);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 77)) << h.LastLine();
}

TEST(Context, MotionBlocksRecordKeyframes) {
  Harness h;
  h.Do("Shutter", {F(0), F(1)});
  h.Do("WorldBegin");
  h.Do("MotionBegin", {FA({0, 1})});
  h.Do("Translate", {F(0), F(0), F(0)});
  h.Do("Translate", {F(1), F(0), F(0)});
  h.Do("MotionEnd");
  Sphere(h);
  h.Do("MotionBegin", {FA({0, 0.5f})});
  h.Do("Sphere", {F(1), F(-1), F(1), F(360)});
  h.Do("Sphere", {F(2), F(-2), F(2), F(360)});
  h.Do("MotionEnd");
  h.Do("WorldEnd");
  const Scene& s = *h.scenes.at(0);
  ASSERT_EQ(s.primitives.size(), 2u);
  const MovingTransform& m = s.primitives[0].cameraFromObject;
  ASSERT_TRUE(m.IsMoving());
  EXPECT_EQ(m.times, (std::vector<float>{0, 1}));
  ExpectNear(m.keys[1].TransformPoint(Vec3(0, 0, 0)), Vec3(1, 0, 0));
  ASSERT_TRUE(s.primitives[1].IsDeforming());
  EXPECT_EQ(s.primitives[1].times, (std::vector<float>{0, 0.5f}));
  EXPECT_EQ(s.primitives[1].keys[1]->F(0), 2.0f);
  // Transform motion and deformation both render: nothing to report.
  EXPECT_TRUE(h.sink.lines.empty()) << h.LastLine();
  EXPECT_TRUE(s.notRendered.empty());
}

TEST(Context, MotionAtOtherTimesThanTheCamerasIsTakenAtTheUnionOfTheTimes) {
  // The camera moves 2 along x over [0, 1]; an object moves up and back
  // over [0, 0.5, 1]: keys at 0, 0.5, 1, each the two motions composed.
  Harness h;
  h.Do("MotionBegin", {FA({0, 1})});
  h.Do("Translate", {F(0), F(0), F(0)});
  h.Do("Translate", {F(2), F(0), F(0)});
  h.Do("MotionEnd");
  h.Do("WorldBegin");
  h.Do("MotionBegin", {FA({0, 0.5f, 1})});
  h.Do("Translate", {F(0), F(0), F(0)});
  h.Do("Translate", {F(0), F(1), F(0)});
  h.Do("Translate", {F(0), F(0), F(0)});
  h.Do("MotionEnd");
  Sphere(h);
  h.Do("WorldEnd");
  EXPECT_TRUE(h.sink.lines.empty()) << h.LastLine();
  const MovingTransform& m = h.scenes.at(0)->primitives.at(0).cameraFromObject;
  ASSERT_EQ(m.times, (std::vector<float>{0, 0.5f, 1}));
  ExpectNear(m.keys[0].TransformPoint(Vec3(0, 0, 0)), Vec3(0, 0, 0));
  ExpectNear(m.keys[1].TransformPoint(Vec3(0, 0, 0)), Vec3(1, 1, 0));
  ExpectNear(m.keys[2].TransformPoint(Vec3(0, 0, 0)), Vec3(2, 0, 0));
  ExpectNear(m.At(0.25).TransformPoint(Vec3(0, 0, 0)), Vec3(0.5, 0.5, 0));
}

TEST(Context, MotionBlockWithWrongKeyCountIsAnError) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("MotionBegin", {FA({0, 1, 2})}, {}, 10);
  h.Do("Translate", {F(1), F(0), F(0)});
  h.Do("Translate", {F(2), F(0), F(0)});
  h.Do("MotionEnd");
  ASSERT_EQ(h.sink.ErrorCount(), 1);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 10)) << h.LastLine();
  EXPECT_EQ(h.context.CurrentTransform().keys.size(), 2u);
}

TEST(Context, UnclosedMotionBlockIsReportedAtTheNextStructuralRequest) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("MotionBegin", {FA({0, 1})});
  h.Do("Translate", {F(1), F(0), F(0)});
  h.Do("Translate", {F(2), F(0), F(0)});
  h.Do("WorldEnd", {}, {}, 20);
  EXPECT_GE(h.sink.ErrorCount(), 1);
  EXPECT_TRUE(IsErrorAt(h.sink.lines[0], 20)) << h.sink.lines[0];
  EXPECT_EQ(h.scenes.size(), 1u);
}

TEST(Context, UnmatchedEndsAreErrorsWithTheirLocation) {
  Harness h;
  h.Do("AttributeEnd", {}, {}, 11);
  h.Do("TransformEnd", {}, {}, 12);
  h.Do("WorldEnd", {}, {}, 13);
  h.Do("FrameEnd", {}, {}, 14);
  h.Do("ObjectEnd", {}, {}, 15);
  h.Do("MotionEnd", {}, {}, 16);
  ASSERT_EQ(h.sink.ErrorCount(), 6);
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(IsErrorAt(h.sink.lines[i], 11 + i)) << h.sink.lines[i];
  EXPECT_EQ(h.context.BlockDepth(), 0);
}

TEST(Context, MismatchedNestingClosesInnerBlocksWithAnError) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("AttributeBegin", {}, {}, 5);
  h.Do("TransformBegin", {}, {}, 6);
  h.Do("Color", {FA({0, 0, 0})});
  h.Do("AttributeEnd", {}, {}, 8);
  ASSERT_EQ(h.sink.ErrorCount(), 1);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 8));
  EXPECT_NE(h.LastLine().find("test.rib:6"), std::string::npos) << h.LastLine();
  EXPECT_EQ(h.context.CurrentAttributes().color, Color(1));
  EXPECT_EQ(h.context.BlockDepth(), 1);
}

TEST(Context, EndsDoNotCloseBlocksAcrossTheWorldOrAnInstance) {
  Harness h;
  h.Do("AttributeBegin");
  h.Do("WorldBegin");
  h.Do("AttributeEnd", {}, {}, 3);  // the open AttributeBegin is outside this world
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 3)) << h.LastLine();
  EXPECT_TRUE(h.context.InWorld());
  h.Do("ObjectBegin", {I(1)});
  h.Do("AttributeEnd", {}, {}, 5);
  h.Do("ObjectEnd");
  h.Do("AttributeBegin");
  h.Do("Color", {FA({0, 0, 1})});
  h.Do("ObjectInstance", {I(1)}, {}, 9);  // its AttributeEnd must not close ours
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 5)) << h.LastLine();  // reported where it was written
  EXPECT_EQ(h.context.CurrentAttributes().color, Color(0, 0, 1));
  h.Do("AttributeEnd");
  h.Do("WorldEnd");
  EXPECT_EQ(h.scenes.size(), 1u);
  EXPECT_EQ(h.context.BlockDepth(), 1);
  EXPECT_EQ(h.sink.ErrorCount(), 2);
}

TEST(Context, WorldStructureErrors) {
  Harness h;
  Sphere(h, 3);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 3)) << h.LastLine();
  h.Do("WorldBegin", {}, {}, 4);
  h.Do("WorldBegin", {}, {}, 5);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 5)) << h.LastLine();
  h.Do("FrameBegin", {}, {}, 6);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 6)) << h.LastLine();
  h.Do("AttributeBegin", {}, {}, 7);
  h.Do("WorldEnd", {}, {}, 8);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 8)) << h.LastLine();
  EXPECT_EQ(h.sink.ErrorCount(), 4);
  EXPECT_EQ(h.scenes.size(), 1u);
  EXPECT_FALSE(h.context.InWorld());
  EXPECT_EQ(h.context.BlockDepth(), 0);
}

TEST(Context, UnknownCoordinateSystemIsAnError) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("Translate", {F(1), F(0), F(0)});
  h.Do("CoordSysTransform", {S("nowhere")}, {}, 9);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 9)) << h.LastLine();
  ExpectNear(h.context.CurrentTransform().First().TransformPoint(Vec3(0, 0, 0)), Vec3(1, 0, 0));
}

TEST(Context, CoordinateSystemsAndScopedOnes) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("Translate", {F(0), F(2), F(0)});
  h.Do("CoordinateSystem", {S("up")});
  h.Do("AttributeBegin");
  h.Do("Translate", {F(3), F(0), F(0)});
  h.Do("ScopedCoordinateSystem", {S("local")});
  EXPECT_TRUE(h.context.CameraFromSpace("local").has_value());
  h.Do("AttributeEnd");
  EXPECT_FALSE(h.context.CameraFromSpace("local").has_value());
  h.Do("Identity");
  h.Do("CoordSysTransform", {S("up")});
  ExpectNear(h.context.CurrentTransform().First().TransformPoint(Vec3(0, 0, 0)), Vec3(0, 2, 0));
  h.Do("CoordinateSystem", {S("world")}, {}, 30);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 30));
}

TEST(Context, ScopedCoordinateSystemTravelsWithThePrimitive) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("AttributeBegin");
  h.Do("Translate", {F(0), F(0), F(4)});
  h.Do("ScopedCoordinateSystem", {S("pattern")});
  h.Do("Translate", {F(1), F(0), F(0)});
  Sphere(h);
  h.Do("AttributeEnd");
  Sphere(h);
  h.Do("WorldEnd");
  const Scene& s = *h.scenes.at(0);
  const Primitive& inside = s.primitives.at(0);
  LocalSpaces local;
  local.cameraFromObject = inside.cameraFromObject.First();
  local.scoped = inside.attributes->scopedSpaces.get();
  // The sphere's centre sits one unit along x of "pattern" space.
  std::optional<Matrix4> m = s.spaces.SpaceTransform("object", "pattern", local);
  ASSERT_TRUE(m);
  ExpectNear(m->TransformPoint(Vec3(0, 0, 0)), Vec3(1, 0, 0));
  // Outside the block the name is unknown, and it never became global.
  EXPECT_FALSE(s.primitives.at(1).attributes->scopedSpaces);
  EXPECT_FALSE(s.spaces.CameraFrom("pattern").has_value());
}

TEST(Context, OrientationFollowsTheCoordinateSystemUnlessReversed) {
  Harness h;
  h.Do("WorldBegin");
  const Matrix4 mirror = Matrix4::Scale(1, 1, -1);
  // Default "outside": the orientation matches the space, so it flips with a
  // mirror (RI 3.2 4.2) and a sphere stays outside-out either way.
  EXPECT_EQ(OrientationOf(h.context.CurrentAttributes(), Matrix4()), Handedness::Left);
  EXPECT_EQ(OrientationOf(h.context.CurrentAttributes(), mirror), Handedness::Right);
  // Camera-space dPdu x dPdv needs negating exactly when the orientation is rh.
  EXPECT_FALSE(FlipsCameraSpaceNormals(h.context.CurrentAttributes(), Matrix4()));
  EXPECT_TRUE(FlipsCameraSpaceNormals(h.context.CurrentAttributes(), mirror));
  h.Do("ReverseOrientation");
  EXPECT_EQ(OrientationOf(h.context.CurrentAttributes(), Matrix4()), Handedness::Right);
  EXPECT_TRUE(FlipsCameraSpaceNormals(h.context.CurrentAttributes(), Matrix4()));
  h.Do("Orientation", {S("outside")});
  EXPECT_FALSE(h.context.CurrentAttributes().orientationReversed);
  h.Do("Orientation", {S("inside")});
  EXPECT_TRUE(h.context.CurrentAttributes().orientationReversed);
  // Explicit hands are taken against the space in force at the call.
  h.Do("Scale", {F(1), F(1), F(-1)});
  h.Do("Orientation", {S("rh")});
  EXPECT_FALSE(h.context.CurrentAttributes().orientationReversed);
  h.Do("Orientation", {S("lh")});
  EXPECT_TRUE(h.context.CurrentAttributes().orientationReversed);
  h.Do("Orientation", {S("sideways")}, {}, 50);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 50));
}

TEST(Context, MirroredWorldKeepsNormalsUnlessReversed) {
  // The usual right-handed export: Scale 1 1 -1 in the camera transform.
  for (bool reverse : {false, true}) {
    Harness h;
    h.Do("Scale", {F(1), F(1), F(-1)});
    h.Do("WorldBegin");
    if (reverse) h.Do("ReverseOrientation");
    Sphere(h);
    h.Do("WorldEnd");
    const Primitive& p = h.scenes.at(0)->primitives.at(0);
    EXPECT_EQ(HandednessOf(p.cameraFromObject.First()), Handedness::Right);
    // Without ReverseOrientation the orientation is rh like the world: the
    // mirrored camera-space cross product points in and must be negated.
    EXPECT_EQ(FlipsCameraSpaceNormals(*p.attributes, p.cameraFromObject.First()), !reverse);
  }
}

TEST(Context, BasisByNameAndMatrix) {
  Harness h;
  const Attributes& a0 = h.context.CurrentAttributes();
  EXPECT_EQ(a0.uBasis.name, "bezier");
  EXPECT_EQ(a0.uBasis.step, 3);
  // RiBezierBasis row 0 is -1 3 -3 1.
  EXPECT_EQ(a0.uBasis.matrix(0, 0), -1.0);
  EXPECT_EQ(a0.uBasis.matrix(1, 1), -6.0);
  std::vector<float> power{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  h.Do("Basis", {S("catmull-rom"), I(1), FA(power), I(4)});
  const Attributes& a = h.context.CurrentAttributes();
  EXPECT_EQ(a.uBasis.name, "catmull-rom");
  EXPECT_EQ(a.uBasis.matrix(3, 1), 1.0);  // 1/2 of the 2 in RI's catmull-rom row 3
  EXPECT_EQ(a.vBasis.step, 4);
  EXPECT_TRUE(a.vBasis.matrix.IsIdentity());
  h.Do("Basis", {S("wiggly"), I(1), S("bezier"), I(3)}, {}, 12);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 12));
}

TEST(Context, TrimCurveIsValidated) {
  Harness h;
  // One closed loop (a triangle) of one linear (order 2) curve with 4 control points: 6 knots.
  h.Do("TrimCurve", {IA({1}), IA({2}), FA({0, 0, 1, 2, 3, 3}), FA({0}), FA({3}), IA({4}),
                     FA({0, 1, 0, 0}), FA({0, 0, 1, 0}), FA({1, 1, 1, 1})});
  ASSERT_TRUE(h.context.CurrentAttributes().trimCurves);
  EXPECT_TRUE(h.sink.lines.empty());
  // An open loop (a segment from (0,0) to (1,1)) is an error at its line.
  h.Do("TrimCurve", {IA({1}), IA({2}), FA({0, 0, 1, 1}), FA({0}), FA({1}), IA({2}), FA({0, 1}),
                     FA({0, 1}), FA({1, 1})},
       {}, 7);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 7));
  EXPECT_NE(h.LastLine().find("not closed"), std::string::npos) << h.LastLine();
  h.Do("TrimCurve", {IA({1}), IA({2}), FA({0, 1}), FA({0}), FA({1}), IA({2}), FA({0, 1}),
                     FA({0, 1}), FA({1, 1})},
       {}, 8);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 8));
}

TEST(Context, GenericAttributesAndDisplacementBound) {
  Harness h;
  h.Do("Attribute", {S("displacementbound")},
       {FloatParam("sphere", {0.5f}), testing::StringParam("coordinatesystem", "world")});
  h.Do("Attribute", {S("identifier")}, {testing::StringParam("name", "ball")});
  DisplacementBound d = h.context.CurrentAttributes().GetDisplacementBound();
  EXPECT_EQ(d.sphere, 0.5f);
  EXPECT_EQ(d.coordinateSystem, "world");
  EXPECT_EQ(h.context.CurrentAttributes().Identifier(), "ball");
}

TEST(Context, TooFewArgumentsIsAnErrorNotACrash) {
  Harness h;
  h.Do("Translate", {F(1)}, {}, 4);
  h.Do("Sphere", {}, {}, 5);
  h.Do("ConcatTransform", {FA({1, 2, 3})}, {}, 6);
  EXPECT_EQ(h.sink.ErrorCount(), 3);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 6));
}

TEST(Context, NotImplementedRequestsWarnOnce) {
  Harness h;
  h.Do("MakeBump", {S("a.tif"), S("a.tx"), S("periodic"), S("periodic"), S("box"), F(1), F(1)});
  h.Do("MakeBump", {S("b.tif"), S("b.tx"), S("periodic"), S("periodic"), S("box"), F(1), F(1)});
  EXPECT_EQ(h.sink.WarningCount(), 1);
  EXPECT_EQ(h.sink.ErrorCount(), 0);
}

TEST(Context, InlineArchiveIsReplayedByReadArchive) {
  Harness h;
  h.Do("ArchiveBegin", {S("ball")});
  h.Do("Sphere", {F(1), F(-1), F(1), F(360)});
  h.Do("ArchiveEnd");
  h.Do("WorldBegin");
  h.Do("ReadArchive", {S("ball")});
  h.Do("ReadArchive", {S("ball")});
  h.Do("WorldEnd");
  EXPECT_EQ(h.scenes.at(0)->primitives.size(), 2u);
  EXPECT_TRUE(h.sink.lines.empty());
}


TEST(Context, EachWorldIsOneSceneWithItsFrameOptions) {
  Harness h;
  h.Do("FrameBegin", {I(1)});
  h.Do("Format", {I(100), I(50), F(1)});
  h.Do("WorldBegin");
  Sphere(h);
  h.Do("WorldEnd");
  h.Do("FrameEnd");
  h.Do("FrameBegin", {I(2)});
  h.Do("WorldBegin");
  h.Do("WorldEnd");
  h.Do("FrameEnd");
  ASSERT_EQ(h.scenes.size(), 2u);
  EXPECT_EQ(h.scenes[0]->options.frameNumber, 1);
  EXPECT_EQ(h.scenes[0]->options.xResolution, 100);
  EXPECT_EQ(h.scenes[0]->primitives.size(), 1u);
  EXPECT_EQ(h.scenes[1]->options.frameNumber, 2);
  EXPECT_EQ(h.scenes[1]->options.xResolution, 640);
  EXPECT_TRUE(h.scenes[1]->primitives.empty());
  EXPECT_TRUE(h.sink.lines.empty());
}

TEST(Context, ObjectsInstancingEachOtherStopWithAnError) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("ObjectBegin", {S("a")});
  h.Do("ObjectInstance", {S("b")});
  h.Do("ObjectEnd");
  h.Do("ObjectBegin", {S("b")});
  h.Do("ObjectInstance", {S("a")});
  h.Do("ObjectEnd");
  h.Do("ObjectInstance", {S("a")}, {}, 9);
  EXPECT_EQ(h.sink.ErrorCount(), 1);
  EXPECT_EQ(h.context.BlockDepth(), 1);
  h.Do("WorldEnd");
  EXPECT_EQ(h.context.BlockDepth(), 0);
}

TEST(Context, ObjectDefinitionLeftOpenIsClosedAtWorldEnd) {
  Harness h;
  h.Do("WorldBegin");
  h.Do("ObjectBegin", {I(4)}, {}, 2);
  Sphere(h);
  h.Do("WorldEnd", {}, {}, 4);
  ASSERT_EQ(h.sink.ErrorCount(), 1);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 4)) << h.LastLine();
  EXPECT_NE(h.LastLine().find("test.rib:2"), std::string::npos);
  ASSERT_EQ(h.scenes.size(), 1u);
  EXPECT_TRUE(h.scenes[0]->primitives.empty());
  h.Do("ObjectInstance", {I(4)}, {}, 5);  // objects die with their world block
  EXPECT_EQ(h.sink.ErrorCount(), 2);
}

TEST(Context, SkewAngleBeyondTheAxesIsAnError) {
  Harness h;
  // y and x are 90 degrees apart: a skew of 90 or more is an error.
  h.Do("Skew", {F(90), F(0), F(1), F(0), F(1), F(0), F(0)}, {}, 3);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 3));
  h.Do("Skew", {F(45), F(0), F(1), F(0), F(1), F(0), F(0)});
  ExpectNear(h.context.CurrentTransform().First().TransformPoint(Vec3(0, 1, 0)), Vec3(1, 1, 0));
  EXPECT_EQ(h.sink.ErrorCount(), 1);
}

TEST(Context, BoundDetailAndShadingAttributes) {
  Harness h;
  h.Do("Bound", {FA({-1, 1, -2, 2, -3, 3})});
  h.Do("ShadingInterpolation", {S("smooth")});
  h.Do("Sides", {I(1)});
  h.Do("Matte", {I(1)});
  h.Do("DetailRange", {F(0), F(1), F(10), F(20)});
  h.Do("GeometricApproximation", {S("flatness"), F(0.5f)});
  h.Do("Opacity", {FA({0.5f, 0.25f, 1})});
  h.Do("TextureCoordinates", {F(1), F(2), F(3), F(4), F(5), F(6), F(7), F(8)});
  const Attributes& a = h.context.CurrentAttributes();
  ASSERT_TRUE(a.bound);
  EXPECT_EQ(a.bound->min, Vec3(-1, -2, -3));
  EXPECT_EQ(a.shadingInterpolation, ShadingInterpolation::Smooth);
  EXPECT_EQ(a.sides, 1);
  EXPECT_TRUE(a.matte);
  EXPECT_EQ(a.detailRange[3], 20.0f);
  EXPECT_EQ(a.geometricApproximation.at("flatness"), 0.5f);
  EXPECT_EQ(a.opacity, Color(0.5f, 0.25f, 1));
  EXPECT_EQ(a.textureCoordinates[7], 8.0f);
  h.Do("Sides", {I(3)}, {}, 20);
  h.Do("ShadingRate", {F(0)}, {}, 21);
  h.Do("Color", {FA({1, 1})}, {}, 22);
  EXPECT_EQ(h.sink.ErrorCount(), 3);
  EXPECT_TRUE(IsErrorAt(h.LastLine(), 22));
}

TEST(Context, ColorSamplesConvertColoursToRgb) {
  Harness h;
  // One-sample (grey) colours: nRGB = [1 1 1], RGBn = [1/3 1/3 1/3].
  h.Do("ColorSamples", {FA({1, 1, 1}), FA({1.0f / 3, 1.0f / 3, 1.0f / 3})});
  h.Do("Color", {FA({0.25f})});
  EXPECT_EQ(h.context.CurrentAttributes().color, Color(0.25f));
  EXPECT_TRUE(h.sink.lines.empty()) << h.LastLine();
}

TEST(Context, ClippingPlaneIsStoredInCameraSpace) {
  Harness h;
  h.Do("Translate", {F(0), F(0), F(5)});
  h.Do("ClippingPlane", {F(0), F(0), F(1), F(0), F(0), F(2)});
  ASSERT_EQ(h.context.CurrentOptions().clippingPlanes.size(), 1u);
  const ClippingPlane& c = h.context.CurrentOptions().clippingPlanes[0];
  ExpectNear(c.point, Vec3(0, 0, 6));
  ExpectNear(c.normal, Vec3(0, 0, 2));
}

}  // namespace
}  // namespace reyes

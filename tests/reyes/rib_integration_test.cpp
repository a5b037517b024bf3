// RIB text through the real parser into the Context: the whole front end.

#include <gtest/gtest.h>

#include "tests/reyes/parsed_rib.h"

namespace reyes {
namespace {

using Parsed = testing::ParsedRib;

void Parse(Parsed& out, const std::string& text) {
  testing::ParseRib(out, text);
}

TEST(RibIntegration, SimpleSceneBecomesOneScene) {
  Parsed p;
  Parse(p, R"(Format 640 480 1
Projection "perspective" "fov" [90]
Translate 0 0 5
WorldBegin
  LightSource "pointlight" 1 "intensity" [10]
  AttributeBegin
    Color [1 0 0]
    Surface "plastic" "Kd" [0.8]
    Sphere 1 -1 1 360
  AttributeEnd
  Translate 1 0 0
  Disk 0 1 360
WorldEnd
)");
  EXPECT_TRUE(p.ok);
  EXPECT_TRUE(p.sink.lines.empty()) << p.sink.lines.front();
  ASSERT_EQ(p.scenes.size(), 1u);
  const Scene& s = *p.scenes[0];
  EXPECT_EQ(s.options.projection, ProjectionKind::Perspective);
  ASSERT_EQ(s.lights.size(), 1u);
  ASSERT_EQ(s.primitives.size(), 2u);
  EXPECT_EQ(s.primitives[0].Kind(), rib::RequestId::Sphere);
  EXPECT_EQ(s.primitives[0].attributes->color, Color(1, 0, 0));
  ASSERT_TRUE(s.primitives[0].attributes->surface);
  EXPECT_EQ(s.primitives[0].attributes->surface->name, "plastic");
  EXPECT_EQ(s.primitives[1].Kind(), rib::RequestId::Disk);
  EXPECT_EQ(s.primitives[1].attributes->color, Color(1));
  EXPECT_EQ(s.primitives[1].attributes->lights, (std::vector<int>{0}));
  // Disk centre: object (0,0,0) -> world (1,0,0) -> camera (1,0,5).
  Vec3 c = s.primitives[1].cameraFromObject.First().TransformPoint(Vec3(0, 0, 0));
  EXPECT_NEAR(c.x, 1.0, 1e-12);
  EXPECT_NEAR(c.z, 5.0, 1e-12);
}

TEST(RibIntegration, SemanticErrorsNameTheRibLine) {
  Parsed p;
  Parse(p, "WorldBegin\nAttributeBegin\nAttributeEnd\nAttributeEnd\nWorldEnd\n");
  EXPECT_FALSE(p.ok);
  ASSERT_EQ(p.sink.ErrorCount(), 1);
  EXPECT_EQ(p.sink.lines[0].rfind("scene.rib:4: error:", 0), 0u) << p.sink.lines[0];
  EXPECT_EQ(p.scenes.size(), 1u);
}

}  // namespace
}  // namespace reyes

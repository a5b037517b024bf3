// Nothing is dropped silently: every request the renderer parses but does
// not render yet is one warning per request name per render, with how many
// were skipped, and the scene lists them (for --stats and --check).

#include <gtest/gtest.h>

#include "tests/reyes/parsed_rib.h"

namespace reyes {
namespace {

using Parsed = testing::ParsedRib;

// One world block holding each kind of request that is parsed but not
// rendered, some of them more than once, between geometry that renders
// (NuPatch renders since issue 15).
const char* kWorld =
    "WorldBegin\n"                                                                            // 1
    "Sphere 1 -1 1 360\n"                                                                     // 2
    "NuPatch 2 2 [0 0 1 1] 0 1 2 2 [0 0 1 1] 0 1 \"Pw\" [0 0 0 1 1 0 0 1 0 1 0 1 1 1 0 1]\n"  // 3
    "SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"interpolateboundary\"] [0 0] [] [] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n"  // 4 renders
    "NuPatch 2 2 [0 0 1 1] 0 1 2 2 [0 0 1 1] 0 1 \"Pw\" [0 0 0 1 1 0 0 1 0 1 0 1 1 1 0 1]\n"  // 5
    "Curves \"linear\" [2] \"nonperiodic\" \"P\" [0 0 0 1 1 1] \"constantwidth\" [0.1]\n"     // 6 renders
    "Points \"P\" [0 0 0 1 1 1] \"constantwidth\" [0.1]\n"                                    // 7 renders
    "Blobby 1 [1001 0] [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [\"\"]\n"                            // 8
    "Procedural \"DelayedReadArchive\" [\"x.rib\"] [-1 1 -1 1 -1 1]\n"                        // 9
    "MotionBegin [0 1]\nTranslate 0 0 0\nTranslate 1 0 0\nMotionEnd\n"      // 10-13
    "MotionBegin [0 1]\nSphere 1 -1 1 360\nSphere 2 -2 2 360\nMotionEnd\n"  // 14-17
    "NuPatch 2 2 [0 0 1 1] 0 1 2 2 [0 0 1 1] 0 1 \"Pw\" [0 0 0 1 1 0 0 1 0 1 0 1 1 1 0 1]\n"  // 18
    "Patch \"bilinear\" \"P\" [0 0 0 1 0 0 0 1 0 1 1 0]\n"                                    // 19
    "WorldEnd\n";                                                                             // 20

TEST(NotRendered, EachKindIsOneWarningWithItsCountAtItsFirstRequest) {
  Parsed p;
  testing::ParseRib(p, kWorld);
  EXPECT_EQ(p.sink.ErrorCount(), 0) << p.All();
  EXPECT_EQ(p.At(3, "warning", "NuPatch"), 0) << p.All();  // rendered
  EXPECT_EQ(p.At(4, "warning", "SubdivisionMesh"), 0) << p.All();  // rendered
  EXPECT_EQ(p.At(6, "warning", "Curves"), 0) << p.All();  // rendered
  EXPECT_EQ(p.At(7, "warning", "Points"), 0) << p.All();  // rendered
  EXPECT_EQ(p.At(8, "warning", "Blobby is not rendered yet; 1 skipped"), 1) << p.All();
  EXPECT_EQ(p.At(9, "warning", "Procedural is not rendered yet; 1 skipped"), 1) << p.All();
  // Transform motion and deforming primitives render.
  EXPECT_EQ(p.At(10, "warning", "MotionBegin"), 0) << p.All();
  EXPECT_EQ(p.At(14, "warning", "MotionBegin"), 0) << p.All();
  EXPECT_EQ(p.sink.WarningCount(), 2) << p.All();
  ASSERT_EQ(p.scenes.size(), 1u);
  const std::vector<NotRendered>& skipped = p.scenes[0]->notRendered;
  ASSERT_EQ(skipped.size(), 2u);
  EXPECT_EQ(skipped[0].what, "Blobby");
  EXPECT_EQ(skipped[0].count, 1);
  EXPECT_EQ(skipped[0].first.line, 8);
  int total = 0;
  for (const NotRendered& n : skipped) total += n.count;
  EXPECT_EQ(total, 2);
}

TEST(NotRendered, TheCountIsPerRender) {
  Parsed p;
  testing::ParseRib(p, std::string(kWorld) +
                           "WorldBegin\nBlobby 1 [1001 0] [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [\"\"]\n"  // 22
                           "Blobby 1 [1001 0] [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [\"\"]\nWorldEnd\n");
  ASSERT_EQ(p.scenes.size(), 2u);
  EXPECT_EQ(p.At(22, "warning", "Blobby is not rendered yet; 2 skipped"), 1) << p.All();
  ASSERT_EQ(p.scenes[1]->notRendered.size(), 1u);
  EXPECT_EQ(p.scenes[1]->notRendered[0].count, 2);
  EXPECT_EQ(p.sink.WarningCount(), 3) << p.All();
}

TEST(NotRendered, AFrameWithoutAWorldBlockRendersNothingToReport) {
  Parsed p;
  testing::ParseRib(p,
                    "FrameBegin 1\nInterior \"water\"\nFrameEnd\n"
                    "FrameBegin 2\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n");
  EXPECT_TRUE(p.sink.lines.empty()) << p.All();
  ASSERT_EQ(p.scenes.size(), 1u);
  EXPECT_TRUE(p.scenes[0]->notRendered.empty());
}

TEST(NotRendered, ShadersThatNeverRunAndOrthographicDepthOfFieldAreReported) {
  Parsed p;
  testing::ParseRib(p,
                    "DepthOfField 8 0.1 5\n"   // 1
                    "Imager \"background\"\n"  // 2
                    "WorldBegin\n"
                    "Interior \"water\"\nExterior \"fog\"\n"      // 4, 5
                    "Deformation \"bend\"\nInterior \"water\"\n"  // 6, 7
                    "Interior \"null\"\n"                         // "null" binds no shader
                    "Sphere 1 -1 1 360\nWorldEnd\n");
  EXPECT_EQ(p.sink.ErrorCount(), 0) << p.All();
  // (The default projection is orthographic: no lens.)
  EXPECT_EQ(p.At(1, "warning", "DepthOfField with an orthographic camera is not rendered yet"), 1) << p.All();
  EXPECT_EQ(p.At(2, "warning", "Imager is not rendered yet; 1 skipped"), 1) << p.All();
  EXPECT_EQ(p.At(4, "warning", "Interior is not rendered yet; 2 skipped"), 1) << p.All();
  EXPECT_EQ(p.At(5, "warning", "Exterior is not rendered yet; 1 skipped"), 1) << p.All();
  EXPECT_EQ(p.At(6, "warning", "Deformation is not rendered yet; 1 skipped"), 1) << p.All();
  EXPECT_EQ(p.sink.WarningCount(), 5) << p.All();
}

TEST(NotRendered, WhatRendersIsNotReported) {
  Parsed p;
  testing::ParseRib(p,
                    "DepthOfField\n"  // no arguments: a pinhole camera, as rendered
                    "WorldBegin\nSphere 1 -1 1 360\nCone 1 0.5 360\nCylinder 1 -1 1 360\n"
                    "Hyperboloid 1 0 0 0 1 1 360\nParaboloid 1 0 1 360\nDisk 0 1 360\n"
                    "Torus 1 0.25 0 360 360\nPolygon \"P\" [0 0 0 1 0 0 1 1 0]\n"
                    "GeneralPolygon [3] \"P\" [0 0 0 1 0 0 1 1 0]\n"
                    "PointsPolygons [3] [0 1 2] \"P\" [0 0 0 1 0 0 1 1 0]\n"
                    "PointsGeneralPolygons [1] [3] [0 1 2] \"P\" [0 0 0 1 0 0 1 1 0]\n"
                    "Patch \"bilinear\" \"P\" [0 0 0 1 0 0 0 1 0 1 1 0]\n"
                    "PatchMesh \"bilinear\" 2 \"nonperiodic\" 2 \"nonperiodic\" "
                    "\"P\" [0 0 0 1 0 0 0 1 0 1 1 0]\n"
                    "SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"interpolateboundary\"] [0 0] [] [] "
                    "\"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n"
                    "MotionBegin [0]\nTranslate 1 0 0\nMotionEnd\n"  // one time: no motion
                    "Surface \"matte\"\nWorldEnd\n");
  EXPECT_TRUE(p.sink.lines.empty()) << p.All();
  ASSERT_EQ(p.scenes.size(), 1u);
  EXPECT_TRUE(p.scenes[0]->notRendered.empty());
}

}  // namespace
}  // namespace reyes

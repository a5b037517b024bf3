// Options and attributes the renderer does not know (RI 3.2: an
// implementation ignores the options and attributes it does not recognise):
// a warning, once per name per render, never an error; malformed requests
// stay errors. RIB text through the parser into the Context.

#include <gtest/gtest.h>

#include "tests/reyes/parsed_rib.h"

namespace reyes {
namespace {

using Parsed = testing::ParsedRib;

void Parse(Parsed& out, const std::string& text, bool strict = false) {
  rib::ParseOptions options;
  options.strict = strict;
  testing::ParseRib(out, text, {}, options);
}

// Requests of the kind public RIB files for other renderers carry.
const char* kVendorRib =
    "Option \"statistics\" \"endofframe\" [1]\n"                           // 1
    "Option \"foo\" \"bar\" [1]\n"                                         // 2
    "Option \"limits\" \"eyesplits\" [5]\n"                                // 3
    "Option \"limits\" \"bucketsize\" [32 32] \"texturememory\" [1000]\n"  // 4
    "Hider \"hidden\" \"emit\" [1]\n"                                      // 5
    "WorldBegin\n"                                                         // 6
    "Attribute \"visibility\" \"camera\" [1] \"transmission\" [0]\n"       // 7
    "Attribute \"shadingmodel\" \"minsamples\" [4]\n"                      // 8
    "Attribute \"trace\" \"int maxdiffusedepth\" [1]\n"                    // 9
    "Attribute \"user\" \"float weight\" [0.5] \"nodecl\" [1]\n"           // 10
    "Attribute \"dice\" \"binary\" [1] \"hair\" [1]\n"                     // 11
    "Sphere 1 -1 1 360\n"                                                  // 12
    "WorldEnd\n";

TEST(UnknownOptions, AreWarningsThatNameThemNotErrors) {
  Parsed p;
  Parse(p, kVendorRib);
  EXPECT_TRUE(p.ok) << p.All();
  EXPECT_EQ(p.sink.ErrorCount(), 0) << p.All();
  EXPECT_EQ(p.At(1, "warning", "\"statistics\""), 1) << p.All();
  EXPECT_EQ(p.At(2, "warning", "\"foo\""), 1) << p.All();
  EXPECT_EQ(p.At(3, "warning", "'eyesplits'"), 1) << p.All();
  EXPECT_EQ(p.At(4, "warning", "'texturememory'"), 1) << p.All();
  EXPECT_EQ(p.At(4, "warning", "'bucketsize'"), 0) << p.All();
  EXPECT_EQ(p.At(5, "warning", "'emit'"), 1) << p.All();
  EXPECT_EQ(p.At(7, "warning", "\"visibility\""), 1) << p.All();
  EXPECT_EQ(p.At(8, "warning", "\"shadingmodel\""), 1) << p.All();
  EXPECT_EQ(p.At(9, "warning", "\"trace\""), 1) << p.All();
  EXPECT_EQ(p.At(10, "warning", "'nodecl'"), 1) << p.All();
  EXPECT_EQ(p.At(10, "warning", "'weight'"), 0) << p.All();
  EXPECT_EQ(p.At(11, "warning", "'hair'"), 1) << p.All();
  EXPECT_EQ(p.sink.WarningCount(), 10) << p.All();
  // What the renderer reads is kept; the rest is not stored.
  ASSERT_EQ(p.scenes.size(), 1u);
  const Scene& s = *p.scenes[0];
  EXPECT_EQ(s.options.BucketSize(), (std::array<int, 2>{32, 32}));
  EXPECT_EQ(s.options.user.Find("limits", "eyesplits"), nullptr);
  EXPECT_EQ(s.options.user.Find("statistics", "endofframe"), nullptr);
  EXPECT_TRUE(s.options.hiderParams.empty());
  ASSERT_EQ(s.primitives.size(), 1u);
  const Attributes& a = *s.primitives[0].attributes;
  EXPECT_EQ(a.user.Float("user", "weight", 0.0f), 0.5f);
  EXPECT_EQ(a.user.Find("user", "nodecl"), nullptr);
  EXPECT_TRUE(a.DiceBinary());
  EXPECT_EQ(a.user.Find("visibility", "camera"), nullptr);
}

TEST(UnknownOptions, StrictParsingGoesOnPastThem) {
  // --strict makes the first error fatal; these are not errors.
  Parsed p;
  Parse(p, kVendorRib, /*strict=*/true);
  EXPECT_TRUE(p.ok) << p.All();
  EXPECT_EQ(p.scenes.size(), 1u);
  EXPECT_EQ(p.sink.ErrorCount(), 0) << p.All();
}

TEST(UnknownOptions, EachNameIsWarnedAboutOncePerRender) {
  Parsed p;
  Parse(p,
        "FrameBegin 1\n"
        "Option \"statistics\" \"endofframe\" [1]\n"  // 2
        "Option \"statistics\" \"endofframe\" [2]\n"
        "WorldBegin\n"
        "Attribute \"visibility\" \"camera\" [1]\n"  // 5
        "AttributeBegin\nAttribute \"visibility\" \"camera\" [0]\nAttributeEnd\n"
        "Attribute \"user\" \"nodecl\" [1]\nAttribute \"user\" \"nodecl\" [2]\n"  // 9, 10
        "WorldEnd\nFrameEnd\n"
        "FrameBegin 2\n"
        "Option \"statistics\" \"endofframe\" [1]\n"  // 14
        "WorldBegin\n"
        "Attribute \"visibility\" \"camera\" [1]\n"  // 16
        "WorldEnd\nFrameEnd\n");
  EXPECT_EQ(p.sink.ErrorCount(), 0) << p.All();
  EXPECT_EQ(p.sink.WarningCount(), 5) << p.All();
  EXPECT_EQ(p.At(2, "warning", "\"statistics\""), 1) << p.All();
  EXPECT_EQ(p.At(5, "warning", "\"visibility\""), 1) << p.All();
  EXPECT_EQ(p.At(9, "warning", "'nodecl'"), 1) << p.All();
  EXPECT_EQ(p.At(14, "warning", "\"statistics\""), 1) << p.All();
  EXPECT_EQ(p.At(16, "warning", "\"visibility\""), 1) << p.All();
}

TEST(UnknownOptions, AnUnknownHiderIsIgnored) {
  Parsed p;
  Parse(p, "Hider \"raytrace\" \"float maxdepth\" [4]\nWorldBegin\nWorldEnd\n");
  EXPECT_EQ(p.sink.ErrorCount(), 0) << p.All();
  EXPECT_EQ(p.At(1, "warning", "\"raytrace\""), 1) << p.All();
  ASSERT_EQ(p.scenes.size(), 1u);
  EXPECT_EQ(p.scenes[0]->options.hider, "hidden");
}

TEST(UnknownOptions, MalformedRequestsStayErrors) {
  Parsed p;
  Parse(p,
        "Option \"limits\" \"bucketsize\" [16]\n"  // 2 integers declared, 1 given
        "Attribute \"user\" \"flot x\" [1]\n"      // a bad inline declaration
        "Option \"foo\" \"bar\" [1 \"a\"]\n"       // numbers and strings in one array
        "Attribute \"dice\" \"binary\" [0.5]\n"    // not an integer
        "Option 3\n");                             // no category
  EXPECT_EQ(p.sink.ErrorCount(), 5) << p.All();
  for (int line = 1; line <= 5; ++line)
    EXPECT_EQ(p.At(line, "error", ""), 1) << line << "\n" << p.All();
}

TEST(UnknownOptions, ATrimSenseOtherThanInsideOrOutsideIsAnErrorAndKeepsTheSense) {
  Parsed p;
  Parse(p,
        "WorldBegin\n"
        "Attribute \"trimcurve\" \"sense\" [\"outside\"]\n"  // 2
        "Attribute \"trimcurve\" \"sense\" [\"inverse\"]\n"  // 3: not a sense
        "Sphere 1 -1 1 360\n"
        "WorldEnd\n");
  EXPECT_EQ(p.sink.ErrorCount(), 1) << p.All();
  EXPECT_EQ(p.At(3, "error", "\"inside\" or \"outside\""), 1) << p.All();
  ASSERT_EQ(p.scenes.size(), 1u);
  ASSERT_FALSE(p.scenes[0]->primitives.empty());
  EXPECT_EQ(p.scenes[0]->primitives[0].attributes->user.String("trimcurve", "sense", "inside"), "outside");
}

}  // namespace
}  // namespace reyes

// RIB written for later RenderMan releases: their requests are parsed and
// skipped with one warning per request name per render and counted among the
// requests not rendered; conditional RIB keeps the branch whose condition
// holds; unknown display types fall back to a file display.

#include <gtest/gtest.h>

#include "reyes/conditional.h"
#include "tests/reyes/parsed_rib.h"

namespace reyes {
namespace {

using Parsed = testing::ParsedRib;

TEST(LaterReleases, EachRequestNameWarnsOncePerRenderAndIsCounted) {
  Parsed p;
  testing::ParseRib(p,
                    "Integrator \"PxrPathTracer\" \"i\" \"int maxPathLength\" [4]\n"  // 1
                    "WorldBegin\n"                                                     // 2
                    "Bxdf \"PxrDiffuse\" \"a\" \"color diffuseColor\" [1 0 0]\n"       // 3
                    "Bxdf \"PxrDiffuse\" \"b\"\n"                                      // 4
                    "Pattern \"PxrTexture\" \"t\" \"string filename\" [\"x.tex\"]\n"   // 5
                    "Sphere 1 -1 1 360\n"                                              // 6
                    "WorldEnd\n"                                                       // 7
                    "WorldBegin\n"                                                     // 8
                    "Bxdf \"PxrDiffuse\" \"c\"\n"                                      // 9
                    "WorldEnd\n");
  EXPECT_EQ(p.sink.ErrorCount(), 0) << p.All();
  EXPECT_EQ(p.At(1, "warning", "Integrator: a request of a later RenderMan release; skipped, "
                               "the image is computed by the hider and the RSL shaders"),
            1)
      << p.All();
  EXPECT_EQ(p.At(3, "warning", "Bxdf: a request of a later RenderMan release; skipped, surfaces "
                               "keep their Surface shader"),
            1)
      << p.All();
  EXPECT_EQ(p.At(5, "warning", "Pattern: a request of a later RenderMan release"), 1) << p.All();
  EXPECT_EQ(p.At(9, "warning", "Bxdf: a request of a later RenderMan release"), 1) << p.All();
  EXPECT_EQ(p.sink.WarningCount(), 4) << p.All();  // not again at WorldEnd
  ASSERT_EQ(p.scenes.size(), 2u);
  const std::vector<NotRendered>& first = p.scenes[0]->notRendered;
  ASSERT_EQ(first.size(), 3u);
  EXPECT_EQ(first[0].what, "Integrator");
  EXPECT_EQ(first[1].what, "Bxdf");
  EXPECT_EQ(first[1].count, 2);
  EXPECT_EQ(first[1].first.line, 3);
  EXPECT_EQ(first[1].Message(),
            "Bxdf: a request of a later RenderMan release; 2 skipped, surfaces keep their Surface "
            "shader");
  EXPECT_EQ(p.scenes[0]->primitives.size(), 1u);
  ASSERT_EQ(p.scenes[1]->notRendered.size(), 1u);
  EXPECT_EQ(p.scenes[1]->notRendered[0].count, 1);
}

TEST(LaterReleases, ANameNoReleaseHadStaysAnError) {
  Parsed p;
  testing::ParseRib(p, "WorldBegin\nBxdff \"PxrDiffuse\" \"a\"\nSphere 1 -1 1 360\nWorldEnd\n");
  EXPECT_EQ(p.At(2, "error", "unknown request 'Bxdff'"), 1) << p.All();
  ASSERT_EQ(p.scenes.size(), 1u);
  EXPECT_EQ(p.scenes[0]->primitives.size(), 1u);  // the stream stays in sync
}

TEST(LaterReleases, ABadLaterRequestIsAnErrorAtItsLine) {
  Parsed p;
  testing::ParseRib(p, "WorldBegin\nSphere 1 -1 1 360\nShaderLayer \"surface\" 3\nWorldEnd\n");
  EXPECT_EQ(p.At(3, "error", "ShaderLayer"), 1) << p.All();
  ASSERT_EQ(p.scenes.size(), 1u);
}

// The scene of the branch taken: its Color and how many spheres it holds.
struct Outcome {
  float red = -1;
  size_t primitives = 0;
};
Outcome RunScene(Parsed& p, const std::string& options, const std::string& world) {
  testing::ParseRib(p, options + "WorldBegin\n" + world + "WorldEnd\n");
  Outcome o;
  if (p.scenes.size() != 1) return o;
  o.primitives = p.scenes[0]->primitives.size();
  if (o.primitives > 0) o.red = p.scenes[0]->primitives.back().attributes->color[0];
  return o;
}

TEST(ConditionalRib, KeepsTheFirstBranchWhoseConditionHolds) {
  const std::string world =
      "IfBegin \"$user:pass == 'shadow'\"\nColor [0.1 0 0]\nSphere 1 -1 1 360\n"
      "ElseIf \"$user:pass == 'beauty' && $user:level >= 2\"\nColor [0.2 0 0]\n"
      "ElseIf \"$user:pass == 'beauty'\"\nColor [0.3 0 0]\n"
      "Else\nColor [0.4 0 0]\nIfEnd\nSphere 1 -1 1 360\n";
  struct Case {
    std::string options;
    float red;
    size_t primitives;
  };
  for (const Case& c : std::vector<Case>{
           {"Option \"user\" \"string pass\" [\"shadow\"]\n", 0.1f, 2},
           {"Option \"user\" \"string pass\" [\"beauty\"] \"int level\" [3]\n", 0.2f, 1},
           {"Option \"user\" \"string pass\" [\"beauty\"] \"int level\" [1]\n", 0.3f, 1},
           {"Option \"user\" \"string pass\" [\"matte\"]\n", 0.4f, 1},
           {"", 0.4f, 1},  // no pass at all: every comparison is false
       }) {
    Parsed p;
    Outcome o = RunScene(p, c.options, world);
    EXPECT_EQ(p.sink.ErrorCount(), 0) << c.options << p.All();
    EXPECT_EQ(p.sink.WarningCount(), 0) << c.options << p.All();
    EXPECT_EQ(o.primitives, c.primitives) << c.options;
    EXPECT_FLOAT_EQ(o.red, c.red) << c.options;
  }
}

TEST(ConditionalRib, NestedBlocksInsideABranchNotTakenAreSkippedWhole) {
  Parsed p;
  Outcome o = RunScene(p, "Option \"user\" \"int on\" [0]\n",
                  "IfBegin \"$user:on == 1\"\n"
                  "  IfBegin \"$user:on == 0\"\n  Sphere 1 -1 1 360\n  Else\n  Sphere 1 -1 1 360\n  IfEnd\n"
                  "Else\nColor [0.5 0 0]\nIfEnd\nSphere 1 -1 1 360\n");
  EXPECT_EQ(p.sink.ErrorCount(), 0) << p.All();
  EXPECT_EQ(o.primitives, 1u);
  EXPECT_FLOAT_EQ(o.red, 0.5f);
}

TEST(ConditionalRib, AnExpressionItCannotEvaluateWarnsOnceAndIsFalse) {
  Parsed p;
  Outcome o = RunScene(p, "",
                  "IfBegin \"concat($user:shot, 'x') == 'sh01x'\"\nColor [0.1 0 0]\nElse\nColor [0.6 0 0]\nIfEnd\n"  // 2-6
                  "IfBegin \"concat($user:shot, 'x') == 'sh01x'\"\nColor [0.1 0 0]\nIfEnd\n"                         // 7-9
                  "Sphere 1 -1 1 360\n");
  EXPECT_EQ(p.sink.ErrorCount(), 0) << p.All();
  EXPECT_EQ(p.At(2, "warning", "IfBegin \"concat($user:shot, 'x') == 'sh01x'\": the function 'concat' is not "
                               "supported; taken as false"),
            1)
      << p.All();
  EXPECT_EQ(p.sink.WarningCount(), 1) << p.All();
  EXPECT_FLOAT_EQ(o.red, 0.6f);
}

// $user:NAME reads Attribute "user" NAME of the current attributes when it is
// set (so a condition can follow the attribute block it sits in), else
// Option "user" NAME; $Attribute:user:NAME and $Option:user:NAME name one.
TEST(ConditionalRib, AttributeUserComesBeforeOptionUser) {
  const std::string options = "Option \"user\" \"string shot\" [\"sq010_sh020\"] \"string look\" [\"day\"]\n";
  struct Case {
    std::string world;
    float red;
  };
  const std::string branch = "Color [0.1 0 0]\nElse\nColor [0.6 0 0]\nIfEnd\nSphere 1 -1 1 360\n";
  for (const Case& c : std::vector<Case>{
           {"IfBegin \"$user:shot =~ '^sq010_'\"\n" + branch, 0.1f},
           {"IfBegin \"$user:shot =~ 'sh(01|03)0$'\"\n" + branch, 0.6f},
           {"Attribute \"user\" \"string look\" [\"night\"]\nIfBegin \"$user:look == 'night'\"\n" + branch, 0.1f},
           {"Attribute \"user\" \"string look\" [\"night\"]\nIfBegin \"$Option:user:look == 'day'\"\n" + branch,
            0.1f},
           {"IfBegin \"$Attribute:user:look == 'day'\"\n" + branch, 0.6f},  // no such attribute
           {"AttributeBegin\nAttribute \"user\" \"string look\" [\"night\"]\nAttributeEnd\n"
            "IfBegin \"$user:look == 'day'\"\n" + branch, 0.1f},  // the attribute ended with its block
       }) {
    Parsed p;
    Outcome o = RunScene(p, options, c.world);
    EXPECT_EQ(p.sink.ErrorCount(), 0) << c.world << p.All();
    EXPECT_EQ(p.sink.WarningCount(), 0) << c.world << p.All();
    EXPECT_FLOAT_EQ(o.red, c.red) << c.world;
  }
}

TEST(ConditionalRib, UnbalancedBlocksAreErrorsAtTheirLines) {
  Parsed p;
  testing::ParseRib(p, "IfEnd\nElse\nElseIf \"1\"\nIfBegin \"1 == 1\"\nElse\nElse\nIfEnd\n");
  EXPECT_EQ(p.At(1, "error", "IfEnd without IfBegin"), 1) << p.All();
  EXPECT_EQ(p.At(2, "error", "Else without IfBegin"), 1) << p.All();
  EXPECT_EQ(p.At(3, "error", "ElseIf without IfBegin"), 1) << p.All();
  EXPECT_EQ(p.At(6, "error", "Else after Else"), 1) << p.All();
}

TEST(ConditionalRib, FinishReportsAnIfBeginWithoutIfEnd) {
  rib::CollectingSink sink;
  Context context(sink, nullptr);
  rib::Parser parser(context, sink);
  parser.ParseString("Option \"user\" \"int a\" [1]\nIfBegin \"$user:a == 1\"\nWorldBegin\n", "scene.rib");
  EXPECT_EQ(sink.ErrorCount(), 0);
  context.Finish();
  ASSERT_EQ(sink.ErrorCount(), 1);
  EXPECT_EQ(sink.lines.back(), "scene.rib:2: error: IfBegin has no IfEnd");
}

ConditionValue Lookup(std::string_view name) {
  ConditionValue v;
  if (name == "user:pass") {
    v.defined = v.isString = true;
    v.text = "beauty";
  } else if (name == "user:level" || name == "level") {
    v.defined = true;
    v.number = 2;
  }
  return v;
}

TEST(Condition, EvaluatesComparisonsAndLogic) {
  struct Case {
    const char* text;
    bool expected;
  };
  for (const Case& c : std::vector<Case>{
           {"$user:pass == 'beauty'", true},
           {"$user:pass == \"beauty\"", true},
           {"$user:pass != 'beauty'", false},
           {"$user:pass == 'shadow' || $user:level == 2", true},
           {"$user:pass == 'beauty' && $user:level > 2", false},
           {"!($user:level < 2)", true},
           {"$level <= 2 && $level >= 2", true},
           {"$user:level == 'two'", false},  // a number is never a string
           {"$user:level != 'two'", true},
           {"defined(user:pass) && !defined(user:nothing)", true},
           {"defined($user:pass)", true},
           {"$user:nothing == ''", false},  // undefined equals nothing
           {"$user:nothing", false},
           {"$user:level", true},
           {"((($user:level == 2)))", true},
           {"'b' < 'c'", true},
           {"1.5 > 1", true},
           {"true && !false", true},
           {"$user:pass =~ 'b.*'", true},
           {"$user:pass =~ 'eau'", true},  // a match anywhere in the string
           {"$user:pass =~ '^eau'", false},
           {"$user:pass =~ '^(shadow|beauty)$' && $user:level == 2", true},
           {"!($user:pass =~ 'x')", true},
           {"$user:level =~ '2'", false},    // a number matches no pattern
           {"$user:nothing =~ '.*'", false},  // nor does an undefined variable
           {"$user:pass =~ '^b[a-z]{5}$'", true},
           {"$user:pass =~ '^b[a-z]{4}$'", false},
           {"$user:pass =~ '^b[a-z]{2,}$'", true},
           {"$user:pass =~ '^b[a-z]{,4}$'", false},
       }) {
    bool result = !c.expected;
    std::string error;
    ASSERT_TRUE(EvaluateCondition(c.text, Lookup, &result, &error)) << c.text << ": " << error;
    EXPECT_EQ(result, c.expected) << c.text;
  }
}

TEST(Condition, WhatItDoesNotHaveIsAnError) {
  for (const char* text : {"$user:pass =~ '(b'", "$user:pass =~ 1", "$user:pass =~", "$user:pass =~ '(b)\\1'",
                           "$user:pass =~ '((a{1,100}){1,100}){1,100}'", "$user:pass =~ 'a{2000}'",
                           "$user:pass =~ '(a{100,}){100,}'", "$user:pass =~ '(a{,100}){0,100}'", "concat($user:pass, 'x') == 'beautyx'",
                           "$user:level + 1 == 3", "($user:level == 2", "'open", "",
                           "$ == 1", "$user:pass ==", "== 1"}) {
    bool result = true;
    std::string error;
    EXPECT_FALSE(EvaluateCondition(text, Lookup, &result, &error)) << text;
    EXPECT_FALSE(error.empty()) << text;
    EXPECT_TRUE(result) << text;  // untouched
  }
  // Deep nesting is an error, not a stack overflow.
  std::string deep(100000, '(');
  bool result = false;
  std::string error;
  EXPECT_FALSE(EvaluateCondition(deep + "1", Lookup, &result, &error));
  EXPECT_FALSE(EvaluateCondition(std::string(100000, '!') + "1", Lookup, &result, &error));
}

// A pattern a backtracking matcher takes exponential time over ('(a*)*b'
// against a run of a's: std::regex took 20 s and more for 18 of them)
// matches in time polynomial in the lengths, at the longest lengths allowed.
TEST(Condition, MatchingTakesPolynomialTime) {
  const std::string run(1024, 'a');
  auto lookup = [&](std::string_view name) {
    ConditionValue v;
    if (name == "run") {
      v.defined = v.isString = true;
      v.text = run;
    }
    return v;
  };
  for (const char* text : {"$run =~ '(a*)*b'", "$run =~ '^(a|aa)*b$'", "$run =~ '(((a|b)*)*)*c'"}) {
    bool result = true;
    std::string error;
    ASSERT_TRUE(EvaluateCondition(text, lookup, &result, &error)) << text << ": " << error;
    EXPECT_FALSE(result) << text;
  }
  bool result = false;
  std::string error;
  ASSERT_TRUE(EvaluateCondition("$run =~ '^(a|aa)*$'", lookup, &result, &error)) << error;
  EXPECT_TRUE(result);
  // Longer than that is refused, not matched.
  EXPECT_FALSE(EvaluateCondition("$run =~ '" + std::string(1025, 'a') + "'", lookup, &result, &error));
}

TEST(DisplayFallback, AnUnknownTypeWritesAFileChosenByTheExtension) {
  struct Case {
    const char* display;
    const char* type;
    const char* name;
    const char* format;
  };
  for (const Case& c : std::vector<Case>{
           {"Display \"a.exr\" \"it\" \"rgba\"", "openexr", "a.exr", "OpenEXR"},
           {"Display \"a.TIF\" \"piqsl\" \"rgba\"", "tiff", "a.TIF", "TIFF"},
           {"Display \"a.tiff\" \"xpm\" \"rgb\"", "tiff", "a.tiff", "TIFF"},
           {"Display \"a.png\" \"sdldisplaydriver\" \"rgba\"", "png", "a.png", "PNG"},
           {"Display \"beauty\" \"it\" \"rgba\"", "openexr", "beauty.exr", "OpenEXR"},
           {"Display \"a.jpg\" \"jpeg\" \"rgb\"", "openexr", "a.jpg.exr", "OpenEXR"},
       }) {
    Parsed p;
    testing::ParseRib(p, std::string(c.display) + "\nWorldBegin\nWorldEnd\n");
    EXPECT_EQ(p.sink.ErrorCount(), 0) << p.All();
    EXPECT_EQ(p.Mentions(std::string("the image is written as ") + c.format + " to " + c.name), 1)
        << p.All();
    EXPECT_EQ(p.sink.WarningCount(), 1) << p.All();
    ASSERT_EQ(p.scenes.size(), 1u);
    ASSERT_EQ(p.scenes[0]->options.displays.size(), 1u);
    EXPECT_EQ(p.scenes[0]->options.displays[0].type, c.type);
    EXPECT_EQ(p.scenes[0]->options.displays[0].name, c.name);
  }
  // Its own types, "framebuffer" among them, are kept as they are.
  for (const char* type : {"framebuffer", "openexr", "EXR", "tiff", "file", "png", "zfile", "shadow"}) {
    Parsed p;
    testing::ParseRib(p, std::string("Display \"a\" \"") + type + "\" \"rgba\"\nWorldBegin\nWorldEnd\n");
    EXPECT_EQ(p.sink.WarningCount(), 0) << type << p.All();
    ASSERT_EQ(p.scenes.size(), 1u);
    EXPECT_EQ(p.scenes[0]->options.displays[0].type, type);
    EXPECT_EQ(p.scenes[0]->options.displays[0].name, "a");
  }
}

}  // namespace
}  // namespace reyes

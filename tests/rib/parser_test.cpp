// Tests of the RIB parser: every request of requests.def, argument typing,
// parameter lists, Declare, Basis tracking, error messages and strict mode.

#include "rib/parser.h"

#include <gtest/gtest.h>

#include <map>

#include "rib_test_util.h"

namespace rib {
namespace {

using test::Parse;
using test::ParseResult;
using test::RecordingTarget;

// Requests whose arguments must make sense for the counts or the parser.
const std::map<RequestId, std::string>& SampleOverrides() {
  static const std::map<RequestId, std::string> samples = {
      {RequestId::Declare, "Declare \"myparam\" \"uniform float\""},
      {RequestId::Color, "Color [1 0.5 0]"},
      {RequestId::Opacity, "Opacity [1 1 1]"},
      {RequestId::ColorSamples, "ColorSamples [1 0 0 0 1 0 0 0 1] [1 0 0 0 1 0 0 0 1]"},
      {RequestId::Basis, "Basis \"b-spline\" 1 [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] 4"},
      {RequestId::Polygon, "Polygon \"P\" [0 0 0 1 0 0 1 1 0] \"Cs\" [1 0 0 0 1 0 0 0 1]"},
      {RequestId::GeneralPolygon,
       "GeneralPolygon [4 3] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0 .2 .2 0 .5 .2 0 .5 .5 0]"},
      {RequestId::PointsPolygons,
       "PointsPolygons [3 3] [0 1 2 0 2 3] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]"},
      {RequestId::PointsGeneralPolygons,
       "PointsGeneralPolygons [1 1] [3 3] [0 1 2 0 2 3] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]"},
      {RequestId::Patch, "Patch \"bilinear\" \"P\" [0 0 0 1 0 0 0 1 0 1 1 0]"},
      {RequestId::PatchMesh,
       "PatchMesh \"bilinear\" 2 \"nonperiodic\" 2 \"nonperiodic\" \"P\" [0 0 0 1 0 0 0 1 0 1 1 "
       "0]"},
      {RequestId::NuPatch,
       "NuPatch 2 2 [0 0 1 1] 0 1 2 2 [0 0 1 1] 0 1 \"Pw\" [0 0 0 1 1 0 0 1 0 1 0 1 1 1 0 1]"},
      {RequestId::TrimCurve, "TrimCurve [1] [2] [0 0 1 1] [0] [1] [2] [0 1] [0 1] [1 1]"},
      {RequestId::SubdivisionMesh,
       "SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"creasemethod\"] [0 0 1] [] [] [\"chaikin\"] "
       "\"P\" [0 0 0 1 0 0 1 1 0 0 1 0]"},
      {RequestId::HierarchicalSubdivisionMesh,
       "HierarchicalSubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"creasemethod\"] [0 0 1] [] [] "
       "[\"chaikin\"] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]"},
      {RequestId::Points, "Points \"P\" [0 0 0 1 1 1] \"width\" [0.1 0.2]"},
      {RequestId::Volume, "Volume \"box\" [-1 1 -1 1 -1 1] [4 4 4] \"Kd\" [0.5]"},
      {RequestId::Curves,
       "Curves \"linear\" [2] \"nonperiodic\" \"P\" [0 0 0 1 1 1] \"constantwidth\" 0.1"},
      {RequestId::Blobby, "Blobby 1 [1001 0] [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [\"\"]"},
      {RequestId::Procedural, "Procedural \"DelayedReadArchive\" [\"x.rib\"] [-1 1 -1 1 -1 1]"},
      {RequestId::MotionBegin, "MotionBegin [0 1]"},
      {RequestId::ArchiveBegin, "ArchiveBegin \"inline\""},
  };
  return samples;
}

// A sample line generated from the signature alone.
std::string SampleFromSignature(RequestId id) {
  std::string line(RequestName(id));
  std::string_view sig = RequestSignature(id);
  for (size_t i = 0; i < sig.size(); ++i) {
    char c = sig[i];
    int count = 0;
    while (i + 1 < sig.size() && sig[i + 1] >= '0' && sig[i + 1] <= '9')
      count = count * 10 + (sig[++i] - '0');
    switch (c) {
      case 'f':
        line += " 1.5";
        break;
      case 'i':
        line += " 2";
        break;
      case 's':
        line += " \"name\"";
        break;
      case 'H':
        line += " 7";
        break;
      case 'B':
        line += " \"bezier\"";
        break;
      case 'S':
        line += " [\"a\" \"b\"]";
        break;
      case 'I':
        line += " [1 2]";
        break;
      case 'F':
        line += " [";
        for (int k = 0; k < (count ? count : 3); ++k) line += k ? " 1" : "1";
        line += "]";
        break;
      case 'P':
        line += " \"Kd\" [0.5]";
        break;
      default:
        break;
    }
  }
  return line;
}

Arg::Kind KindOf(char letter, const Arg& arg) {
  switch (letter) {
    case 'f':
      return Arg::Kind::Float;
    case 'i':
      return Arg::Kind::Int;
    case 's':
      return Arg::Kind::String;
    case 'F':
      return Arg::Kind::FloatArray;
    case 'I':
      return Arg::Kind::IntArray;
    case 'S':
      return Arg::Kind::StringArray;
    default:
      return arg.kind;  // H and B take either form
  }
}

TEST(Parser, EveryRequestOfTheTableParses) {
  ParseOptions options;
  options.expandArchives = false;  // ArchiveBegin/ReadArchive reach the target
  for (size_t i = 0; i < static_cast<size_t>(RequestId::Count); ++i) {
    RequestId id = static_cast<RequestId>(i);
    auto it = SampleOverrides().find(id);
    std::string line = it != SampleOverrides().end() ? it->second : SampleFromSignature(id);
    ParseResult r = Parse(line, options);
    ASSERT_TRUE(r.ok) << line << "\n" << (r.diagnostics.empty() ? "" : r.diagnostics[0]);
    ASSERT_EQ(r.requests.size(), 1u) << line;
    const Request& req = r.requests[0];
    EXPECT_EQ(req.id, id) << line;
    EXPECT_EQ(req.loc.line, 1);
    EXPECT_EQ(req.loc.FileName(), "test.rib");
    // Every positional letter produced an argument of its kind.
    std::string_view sig = RequestSignature(id);
    size_t arg = 0;
    for (char c : sig) {
      if (c == '|' || c == 'P' || (c >= '0' && c <= '9')) continue;
      ASSERT_LT(arg, req.args.size()) << line;
      EXPECT_EQ(req.args[arg].kind, KindOf(c, req.args[arg])) << line << " arg " << arg;
      ++arg;
    }
    EXPECT_EQ(arg, req.args.size()) << line;
  }
}

TEST(Parser, SubdivisionMeshWithAndWithoutStringArguments) {
  // RISpec 3.2: tags, nargs (two counts a tag), intargs, floatargs; PRMan
  // adds stringargs (and three counts a tag); neither needs the tags at all.
  for (const auto& [line, args] : std::vector<std::pair<std::string, size_t>>{
           {"SubdivisionMesh \"loop\" [3] [0 1 2] \"P\" [0 0 0 1 0 0 0 1 0]", 3},
           {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"crease\"] [2 1] [0 1] [3] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]", 7},
           {"SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"crease\" \"creasemethod\"] [2 1 0 0 0 1] [0 1] [3] "
            "[\"chaikin\"] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]",
            8}}) {
    ParseResult r = Parse(line);
    ASSERT_TRUE(r.ok) << line;
    ASSERT_EQ(r.requests.size(), 1u);
    EXPECT_EQ(r.requests[0].args.size(), args) << line;
    ASSERT_EQ(r.requests[0].params.size(), 1u) << line;
    EXPECT_EQ(r.requests[0].params[0].name, "P");
    if (args == 8) {
      EXPECT_EQ(r.requests[0].args[7].strings, std::vector<std::string>{"chaikin"});
    }
  }
}

TEST(Parser, GeneratedSamplesCoverTheTable) {
  // The generated line of each request without an override is what the
  // table test parsed; check a few of them read as expected.
  EXPECT_EQ(SampleFromSignature(RequestId::Transform).size(),
            std::string("Transform [1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1]").size());
  EXPECT_EQ(SampleFromSignature(RequestId::Sphere), "Sphere 1.5 1.5 1.5 1.5 \"Kd\" [0.5]");
  EXPECT_EQ(SampleFromSignature(RequestId::WorldBegin), "WorldBegin");
}

TEST(Parser, ScalarArgumentsAndValues) {
  ParseResult r = Parse("Format 640 480 1\nScreenWindow -1 1 -.75 .75\nSides 2");
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.requests.size(), 3u);
  EXPECT_EQ(r.requests[0].I(0), 640);
  EXPECT_EQ(r.requests[0].I(1), 480);
  EXPECT_EQ(r.requests[0].F(2), 1.0f);
  EXPECT_EQ(r.requests[0].args[2].kind, Arg::Kind::Float);
  EXPECT_EQ(r.requests[1].F(2), -0.75f);
  EXPECT_EQ(r.requests[1].loc.line, 2);
  EXPECT_EQ(r.requests[2].I(0), 2);
  EXPECT_EQ(r.requests[2].loc.line, 3);
}

TEST(Parser, ArraysWhereScalarsAreExpected) {
  ParseResult r = Parse("Translate [1 2 3]\nRotate [90] 0 0 1\nSurface [\"plastic\"]\nSides [1]");
  ASSERT_TRUE(r.ok) << r.diagnostics[0];
  ASSERT_EQ(r.requests.size(), 4u);
  ASSERT_EQ(r.requests[0].args.size(), 3u);
  EXPECT_EQ(r.requests[0].F(0), 1.0f);
  EXPECT_EQ(r.requests[0].F(1), 2.0f);
  EXPECT_EQ(r.requests[0].F(2), 3.0f);
  EXPECT_EQ(r.requests[1].F(0), 90.0f);
  EXPECT_EQ(r.requests[1].F(3), 1.0f);
  EXPECT_EQ(r.requests[2].S(0), "plastic");
  EXPECT_EQ(r.requests[3].I(0), 1);
}

TEST(Parser, BareNumberRunsWhereArraysAreExpected) {
  ParseResult r =
      Parse("Color 1 0 0\nTransform 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nBound -1 1 -1 1 -1 1");
  ASSERT_TRUE(r.ok) << r.diagnostics[0];
  ASSERT_EQ(r.requests.size(), 3u);
  EXPECT_EQ(r.requests[0].args[0].floats, (std::vector<float>{1, 0, 0}));
  EXPECT_EQ(r.requests[1].args[0].floats.size(), 16u);
  EXPECT_EQ(r.requests[2].args[0].floats, (std::vector<float>{-1, 1, -1, 1, -1, 1}));
}

TEST(Parser, IntegralFloatsAreIntegers) {
  ParseResult r = Parse("Sides 2.0\nPointsPolygons [3.0] [0 1 2] \"P\" [0 0 0 1 0 0 1 1 0]");
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.requests[0].I(0), 2);
  EXPECT_EQ(r.requests[1].args[0].ints, std::vector<int>{3});
}

TEST(Parser, HandlesAreIntegersOrStrings) {
  ParseResult r = Parse(
      "LightSource \"spotlight\" 3\nLightSource \"spotlight\" \"key\"\n"
      "Illuminate \"key\" 0\nObjectBegin 5\nObjectEnd\nObjectInstance 5");
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.requests.size(), 6u);
  EXPECT_EQ(r.requests[0].args[1].kind, Arg::Kind::Int);
  EXPECT_EQ(r.requests[0].I(1), 3);
  EXPECT_EQ(r.requests[1].args[1].kind, Arg::Kind::String);
  EXPECT_EQ(r.requests[1].S(1), "key");
  EXPECT_EQ(r.requests[2].S(0), "key");
  EXPECT_EQ(r.requests[2].I(1), 0);
  EXPECT_EQ(r.requests[5].I(0), 5);
}

TEST(Parser, OptionalArguments) {
  ParseResult r = Parse(
      "FrameBegin\nFrameBegin 3\nDepthOfField\nDepthOfField 22 45 1200\n"
      "SubdivisionMesh \"loop\" [3] [0 1 2] \"P\" [0 0 0 1 0 0 0 1 0]");
  ASSERT_TRUE(r.ok) << r.diagnostics[0];
  ASSERT_EQ(r.requests.size(), 5u);
  EXPECT_TRUE(r.requests[0].args.empty());
  EXPECT_EQ(r.requests[1].I(0), 3);
  EXPECT_TRUE(r.requests[2].args.empty());
  ASSERT_EQ(r.requests[3].args.size(), 3u);
  EXPECT_EQ(r.requests[3].F(2), 1200.0f);
  EXPECT_EQ(r.requests[4].args.size(), 3u);
  EXPECT_NE(r.requests[4].Find("P"), nullptr);
}

TEST(Parser, ParameterListsAreTypedFromDeclarations) {
  ParseResult r = Parse(
      "Surface \"plastic\" \"Kd\" 0.5 \"uniform float Ks\" [.25] \"texturename\" \"grid.tx\" "
      "\"specularcolor\" [1 1 0] \"uniform integer count\" 3 \"uniform string[2] names\" [\"a\" "
      "\"b\"] \"uniform float weight\" 2");
  ASSERT_TRUE(r.ok) << r.diagnostics[0];
  const Request& q = r.requests.at(0);
  ASSERT_EQ(q.params.size(), 7u);
  EXPECT_EQ(q.params[0].name, "Kd");
  EXPECT_EQ(q.params[0].floats, std::vector<float>{0.5f});
  EXPECT_EQ(q.params[1].name, "Ks");
  EXPECT_EQ(q.params[1].floats, std::vector<float>{0.25f});
  EXPECT_EQ(q.params[2].strings, std::vector<std::string>{"grid.tx"});
  EXPECT_EQ(q.params[3].decl.type, DataType::Color);
  EXPECT_EQ(q.params[3].floats, (std::vector<float>{1, 1, 0}));
  EXPECT_EQ(q.params[4].ints, std::vector<int>{3});
  EXPECT_TRUE(q.params[4].floats.empty());
  EXPECT_EQ(q.params[5].strings, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(q.params[6].floats, std::vector<float>{2.0f});  // an integer token for a float
  EXPECT_EQ(q.Find("Ks"), &q.params[1]);
}

TEST(Parser, DeclareUpdatesTheDictionaryAndReachesTheTarget) {
  ParseResult r = Parse(
      "Declare \"tint\" \"uniform color\"\nSurface \"s\" \"tint\" [1 0 0]\n"
      "Declare \"tint\" \"uniform float\"\nSurface \"s\" \"tint\" 2");
  ASSERT_TRUE(r.ok) << r.diagnostics[0];
  ASSERT_EQ(r.requests.size(), 4u);
  EXPECT_EQ(r.requests[0].id, RequestId::Declare);
  EXPECT_EQ(r.requests[0].S(0), "tint");
  EXPECT_EQ(r.requests[1].params.at(0).decl.type, DataType::Color);
  EXPECT_EQ(r.requests[3].params.at(0).decl.type, DataType::Float);
}

TEST(Parser, ColorSamplesChangeColorCounts) {
  ParseResult r = Parse(
      "ColorSamples [1 1 1] [1 1 1]\nColor [0.5]\nSurface \"s\" "
      "\"uniform color c\" [0.25]\nColor [1 0 0]");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.requests.size(), 3u);
  EXPECT_EQ(r.requests[2].params.at(0).decl.colorSamples, 1);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0], "test.rib:4: error: Color: needs 1 values, got 3");
}

TEST(Parser, ArraysSpanLinesAndHoldComments) {
  ParseResult r =
      Parse("Polygon \"P\" [ 0 0 0 # first\n 1 0 0\n## structure\n 1 1 0 ]\nWorldBegin");
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.requests.size(), 2u);
  EXPECT_EQ(r.requests[0].params[0].floats.size(), 9u);
  EXPECT_EQ(r.requests[1].loc.line, 5);
}

TEST(Parser, StructureCommentsBecomeArchiveRecords) {
  ParseOptions options;
  options.keepStructureComments = true;
  ParseResult r = Parse(
      "##RenderMan RIB\nPolygon \"P\" [0 0 0\n## inside\n1 0 0 1 1 0]\n"
      "##after\nWorldBegin",
      options);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.requests.size(), 5u);
  EXPECT_EQ(r.requests[0].id, RequestId::ArchiveRecord);
  EXPECT_EQ(r.requests[0].S(0), "structure");
  EXPECT_EQ(r.requests[0].S(1), "RenderMan RIB");
  EXPECT_EQ(r.requests[1].id, RequestId::Polygon);
  EXPECT_EQ(r.requests[2].S(1), " inside");  // deferred past the request it interrupted
  EXPECT_EQ(r.requests[2].loc.line, 3);
  EXPECT_EQ(r.requests[3].S(1), "after");
  EXPECT_EQ(r.requests[4].id, RequestId::WorldBegin);
}

// ---- Errors: each names file:line, skips the request and goes on.

TEST(ParserErrors, UnknownRequest) {
  ParseResult r = Parse("WorldBegin\nFrobnicate 1 2 \"x\" [3]\nWorldEnd");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0], "test.rib:2: error: unknown request 'Frobnicate'");
  ASSERT_EQ(r.requests.size(), 2u);
  EXPECT_EQ(r.requests[1].id, RequestId::WorldEnd);
}

TEST(ParserErrors, UnbalancedBracket) {
  ParseResult r = Parse("]\nWorldBegin\nSphere 1 -1 1 ] 360\nWorldEnd\nFrameEnd ]");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 3u);
  EXPECT_EQ(r.diagnostics[0], "test.rib:1: error: unbalanced ']'");
  EXPECT_EQ(r.diagnostics[1], "test.rib:3: error: Sphere: unbalanced ']'");
  // Trailing junk makes the request before it malformed.
  EXPECT_EQ(r.diagnostics[2], "test.rib:5: error: FrameEnd: unbalanced ']'");
  ASSERT_EQ(r.requests.size(), 2u);
  EXPECT_EQ(r.requests[1].id, RequestId::WorldEnd);
}

TEST(ParserErrors, UnterminatedArray) {
  ParseResult r = Parse("WorldBegin\nPolygon \"P\" [0 0 0\n1 0 0\n");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0], "test.rib:2: error: Polygon: unterminated array (found end of file)");
  r = Parse("Polygon \"P\" [0 0 0 1 0 0\nSphere 1 -1 1 360");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0],
            "test.rib:1: error: Polygon: unterminated array (found request 'Sphere')");
  ASSERT_EQ(r.requests.size(), 1u);  // resumes at the request that cut the array
  EXPECT_EQ(r.requests[0].id, RequestId::Sphere);
}

TEST(ParserErrors, UnterminatedString) {
  ParseResult r = Parse("WorldBegin\nSurface \"plastic\n");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0], "test.rib:2: error: unterminated string");
  EXPECT_EQ(r.requests.size(), 1u);
}

TEST(ParserErrors, WrongArgumentType) {
  ParseResult r = Parse("Sphere 1 \"minus one\" 1 360\nSides 1.5\nSurface 3\nWorldBegin");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 3u);
  EXPECT_EQ(r.diagnostics[0],
            "test.rib:1: error: Sphere: argument 2: expected a float, found string \"minus one\"");
  EXPECT_EQ(r.diagnostics[1],
            "test.rib:2: error: Sides: argument 1: expected an integer, found number 1.5");
  EXPECT_EQ(r.diagnostics[2],
            "test.rib:3: error: Surface: argument 1: expected a string, found number 3");
  ASSERT_EQ(r.requests.size(), 1u);
  EXPECT_EQ(r.requests[0].id, RequestId::WorldBegin);
}

TEST(ParserErrors, MissingArguments) {
  ParseResult r = Parse("Translate 1 2\nWorldBegin");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0],
            "test.rib:1: error: Translate: missing argument 3 (a float) (found request "
            "'WorldBegin')");
  ASSERT_EQ(r.requests.size(), 1u);
}

TEST(ParserErrors, ExtraArguments) {
  ParseResult r = Parse("Translate 1 2 3 4\nSurface \"s\" \"Kd\" 1 2\nWorldBegin");
  ASSERT_EQ(r.diagnostics.size(), 2u);
  EXPECT_EQ(r.diagnostics[0], "test.rib:1: error: Translate: unexpected extra argument integer 4");
  EXPECT_EQ(r.diagnostics[1], "test.rib:2: error: Surface: unexpected extra argument integer 2");
  ASSERT_EQ(r.requests.size(), 1u);
}

TEST(ParserErrors, FixedSizeArrays) {
  ParseResult r = Parse("Transform [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0]\nBound [0 1 0 1 0]\nWorldBegin");
  ASSERT_EQ(r.diagnostics.size(), 2u);
  EXPECT_EQ(r.diagnostics[0],
            "test.rib:1: error: Transform: argument 1: expected 16 values, got 15");
  EXPECT_EQ(r.diagnostics[1], "test.rib:2: error: Bound: argument 1: expected 6 values, got 5");
  ASSERT_EQ(r.requests.size(), 1u);
}

TEST(ParserErrors, TooManyValuesInScalarArray) {
  ParseResult r = Parse("Translate [1 2 3 4]\nWorldBegin");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0], "test.rib:1: error: Translate: too many values in array (1 extra)");
  EXPECT_EQ(r.requests.size(), 1u);
}

TEST(ParserErrors, ParameterValueTypes) {
  ParseResult r = Parse(
      "Surface \"s\" \"Kd\" \"high\"\nSurface \"s\" \"texturename\" 3\n"
      "Attribute \"dice\" \"binary\" [0.5]\nWorldBegin");
  ASSERT_EQ(r.diagnostics.size(), 3u);
  EXPECT_EQ(r.diagnostics[0],
            "test.rib:1: error: Surface: parameter 'Kd' expects numbers, found string \"high\"");
  EXPECT_EQ(r.diagnostics[1],
            "test.rib:2: error: Surface: parameter 'texturename' expects strings, found integer 3");
  EXPECT_EQ(
      r.diagnostics[2],
      "test.rib:3: error: Attribute: parameter 'binary': expected an integer, found number 0.5");
  EXPECT_EQ(r.requests.size(), 1u);
}

TEST(ParserErrors, UndeclaredParameterIsDroppedButTheRequestGoesThrough) {
  ParseResult r = Parse(
      "Display \"a.exr\" \"openexr\" \"rgba\" \"type\" \"half\" \"mystery\" [1 2 3] "
      "\"compression\" \"zip\"");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0], "test.rib:1: error: Display: undeclared parameter 'mystery'");
  ASSERT_EQ(r.requests.size(), 1u);
  ASSERT_EQ(r.requests[0].params.size(), 2u);
  EXPECT_EQ(r.requests[0].params[0].name, "type");
  EXPECT_EQ(r.requests[0].params[1].name, "compression");
}

TEST(Parser, ShaderRequestsKeepUndeclaredParametersForTheShaderToType) {
  // PRMan types such a parameter from the shader's own declaration; the
  // parser keeps the values as written (numbers or strings) for the target.
  ParseResult r = Parse(
      "Surface \"s\" \"Kd\" 0.5 \"amount\" [0.2 0.3] \"label\" [\"a\" \"b\"] \"one\" \"x\" "
      "\"n\" 3 \"none\" []");
  EXPECT_TRUE(r.ok);
  EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics[0];
  ASSERT_EQ(r.requests.size(), 1u);
  const ParamList& params = r.requests[0].params;
  ASSERT_EQ(params.size(), 6u);
  EXPECT_TRUE(params[0].declared);  // Kd is predeclared
  for (size_t i = 1; i < params.size(); ++i) EXPECT_FALSE(params[i].declared) << params[i].name;
  EXPECT_EQ(params[1].floats, (std::vector<float>{0.2f, 0.3f}));
  EXPECT_EQ(params[2].strings, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(params[3].strings, (std::vector<std::string>{"x"}));
  EXPECT_EQ(params[4].floats, (std::vector<float>{3}));
  EXPECT_EQ(params[5].ValueCount(), 0u);
  for (const char* request :
       {"Surface \"s\"", "Displacement \"s\"", "LightSource \"s\" 1", "AreaLightSource \"s\" 2",
        "Atmosphere \"s\"", "Interior \"s\"", "Exterior \"s\"", "Imager \"s\""}) {
    ParseResult one = Parse(std::string(request) + " \"amount\" [0.2]");
    EXPECT_TRUE(one.diagnostics.empty()) << request << ": " << one.diagnostics[0];
    ASSERT_EQ(one.requests.size(), 1u) << request;
    ASSERT_EQ(one.requests[0].params.size(), 1u) << request;
    EXPECT_FALSE(one.requests[0].params[0].declared) << request;
  }
}

TEST(Parser, OptionAttributeAndHiderKeepUndeclaredParametersForTheRenderer) {
  // Only the renderer knows which of their names it reads (RI 3.2: the
  // others are ignored), so an undeclared one is no parse error.
  ParseResult r = Parse(
      "Option \"foo\" \"bar\" [1]\nAttribute \"user\" \"nodecl\" \"x\"\n"
      "Hider \"hidden\" \"emit\" 1");
  EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics[0];
  ASSERT_EQ(r.requests.size(), 3u);
  for (const Request& q : r.requests) {
    ASSERT_EQ(q.params.size(), 1u);
    EXPECT_FALSE(q.params[0].declared) << RequestName(q.id);
  }
  EXPECT_EQ(r.requests[1].params[0].strings, std::vector<std::string>{"x"});
}

TEST(ParserErrors, UndeclaredValuesMustStillBeWellFormed) {
  // An array of numbers and strings, and any undeclared parameter of a
  // request that binds no shader (Deformation is not typed by its shader).
  ParseResult r = Parse(
      "Surface \"s\" \"mixed\" [1 \"a\"]\nDeformation \"d\" \"amount\" 1\n"
      "Sphere 1 -1 1 360 \"amount\" 1");
  ASSERT_EQ(r.diagnostics.size(), 3u);
  EXPECT_EQ(r.diagnostics[0],
            "test.rib:1: error: Surface: expected a number in array, found string \"a\"");
  EXPECT_EQ(r.diagnostics[1], "test.rib:2: error: Deformation: undeclared parameter 'amount'");
  EXPECT_EQ(r.diagnostics[2], "test.rib:3: error: Sphere: undeclared parameter 'amount'");
}

TEST(ParserErrors, BadDeclare) {
  ParseResult r = Parse(
      "Declare \"foo\" \"uniform squishy\"\nSphere 1 -1 1 360 \"foo\" 1\n"
      "Declare \"bar\" \"float[0]\"");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 3u);
  EXPECT_EQ(r.diagnostics[0], "test.rib:1: error: Declare 'foo': unknown type 'squishy'");
  EXPECT_EQ(r.diagnostics[1], "test.rib:2: error: Sphere: undeclared parameter 'foo'");
  EXPECT_EQ(r.diagnostics[2], "test.rib:3: error: Declare 'bar': bad array size '[0]'");
  ASSERT_EQ(r.requests.size(), 1u);  // the Sphere, without its parameter
  EXPECT_EQ(r.requests[0].id, RequestId::Sphere);
}

TEST(ParserErrors, BadInlineDeclaration) {
  ParseResult r = Parse("Surface \"s\" \"uniform flot Kd\" 1 \"Ks\" 2");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0], "test.rib:1: error: Surface: unknown type 'flot'");
  ASSERT_EQ(r.requests.size(), 1u);
  EXPECT_EQ(r.requests[0].params.size(), 1u);
}

TEST(ParserErrors, StrayValuesBetweenRequests) {
  ParseResult r = Parse("\"lost\" 1 2\nWorldBegin\nWorldEnd");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0], "test.rib:1: error: expected a request name, found string \"lost\"");
  EXPECT_EQ(r.requests.size(), 2u);
}

TEST(ParserErrors, BadBasis) {
  ParseResult r = Parse("Basis \"bezzier\" 3 \"bezier\" 3\nBasis \"bezier\" 0 \"bezier\" 3");
  ASSERT_EQ(r.diagnostics.size(), 2u);
  EXPECT_EQ(r.diagnostics[0], "test.rib:1: error: Basis: unknown basis 'bezzier'");
  EXPECT_EQ(r.diagnostics[1], "test.rib:2: error: Basis: step must be positive, not 0");
  EXPECT_TRUE(r.requests.empty());
}

TEST(ParserErrors, LexerErrorSkipsTheRequest) {
  ParseResult r = Parse("Sphere 1 -1 { 360\nWorldBegin");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0], "test.rib:1: error: bad character '{'");
  ASSERT_EQ(r.requests.size(), 1u);
  EXPECT_EQ(r.requests[0].id, RequestId::WorldBegin);
}

TEST(ParserErrors, MissingFile) {
  RecordingTarget target;
  CollectingSink sink;
  Parser parser(target, sink);
  EXPECT_FALSE(parser.ParseFile("/nonexistent/dir/scene.rib"));
  ASSERT_EQ(sink.lines.size(), 1u);
  EXPECT_EQ(sink.lines[0].rfind("/nonexistent/dir/scene.rib:0: error: cannot open", 0), 0u)
      << sink.lines[0];
}

// A target that reports its own errors.
class ComplainingTarget : public Target {
 public:
  explicit ComplainingTarget(DiagnosticSink& sink) : sink_(sink) {}
  void Handle(const Request& r) override {
    if (r.id == RequestId::AttributeEnd) sink_.Error(r.loc, "unbalanced AttributeEnd");
  }

 private:
  DiagnosticSink& sink_;
};

TEST(ParserErrors, TargetErrorsCountToo) {
  CollectingSink sink;
  ComplainingTarget target(sink);
  Parser parser(target, sink);
  EXPECT_TRUE(parser.ParseString("WorldBegin\nWorldEnd", "a.rib"));
  EXPECT_FALSE(parser.ParseString("WorldBegin\nAttributeEnd", "b.rib"));
  ASSERT_EQ(sink.lines.size(), 1u);
  EXPECT_EQ(sink.lines[0], "b.rib:2: error: unbalanced AttributeEnd");
  EXPECT_TRUE(parser.ParseString("WorldEnd", "c.rib"));  // each parse counts its own errors
}

TEST(Parser, StrictModeStopsAtTheFirstError) {
  ParseOptions strict;
  strict.strict = true;
  ParseResult r = Parse("WorldBegin\nBogus\nSphere 1 -1 1 360\nAlsoBogus\n", strict);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.errors, 1);
  ASSERT_EQ(r.requests.size(), 1u);
  ParseResult lax = Parse("WorldBegin\nBogus\nSphere 1 -1 1 360\nAlsoBogus\n");
  EXPECT_EQ(lax.errors, 2);
  EXPECT_EQ(lax.requests.size(), 2u);
}

TEST(Parser, StrictModeStopsOnAnUndeclaredParameter) {
  ParseOptions strict;
  strict.strict = true;
  ParseResult r = Parse("Sphere 1 -1 1 360 \"zzz\" 1\nWorldBegin", strict);
  EXPECT_FALSE(r.ok);
  // The Sphere itself still went through (minus its parameter), then the parse stopped.
  ASSERT_EQ(r.requests.size(), 1u);
  EXPECT_EQ(r.requests[0].id, RequestId::Sphere);
}

TEST(Parser, EmptyAndCommentOnlyInput) {
  EXPECT_TRUE(Parse("").ok);
  EXPECT_TRUE(Parse("# nothing\n\n   \t\n").ok);
  EXPECT_TRUE(Parse("").requests.empty());
}

}  // namespace
}  // namespace rib

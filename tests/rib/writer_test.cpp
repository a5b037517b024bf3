// Tests of the RIB writer (catrib): canonical text, exact float round trip,
// escapes, and the round trip of catrib over its own output, on a set of
// RIB strings and on every .rib file of the source tree's scenes/ and tests/.

#include "rib/writer.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "rib_test_util.h"

namespace rib {
namespace {

using test::CatRib;

TEST(Writer, CanonicalForm) {
  int errors = 0;
  std::string out = CatRib(
      "Translate [1 2 3]\nColor 1 0 0\nSurface \"plastic\" \"Kd\" .5 \"texturename\" \"a.tx\"\n"
      "PointsPolygons [3] [0 1 2] \"P\" [0 0 0 1 0 0 1 1 0]\nAttribute \"dice\" \"binary\" 1\n"
      "LightSource \"spot\" \"key\"\nDepthOfField\nSides 2.0",
      &errors);
  EXPECT_EQ(errors, 0);
  EXPECT_EQ(out,
            "Translate 1 2 3\n"
            "Color [1 0 0]\n"
            "Surface \"plastic\" \"uniform float Kd\" [0.5] \"uniform string texturename\" "
            "[\"a.tx\"]\n"
            "PointsPolygons [3] [0 1 2] \"vertex point P\" [0 0 0 1 0 0 1 1 0]\n"
            "Attribute \"dice\" \"uniform integer binary\" [1]\n"
            "LightSource \"spot\" \"key\"\n"
            "DepthOfField\n"
            "Sides 2\n");
}

TEST(Writer, UndeclaredShaderParametersAreWrittenByTheirBareNameAndReadBackSo) {
  // No type is known for them here (the renderer types them from the
  // shader), so the canonical form keeps the bare name and the values.
  int errors = 0;
  std::string out =
      CatRib("Displacement \"mydisp\" \"amount\" 0.2 \"label\" \"x\" \"Km\" 1", &errors);
  EXPECT_EQ(errors, 0);
  EXPECT_EQ(
      out, "Displacement \"mydisp\" \"amount\" [0.2] \"label\" [\"x\"] \"uniform float Km\" [1]\n");
  EXPECT_EQ(CatRib(out, &errors), out);
  EXPECT_EQ(errors, 0);
}

TEST(Writer, DeclareAndStructureComments) {
  std::string out = CatRib(
      "##RenderMan RIB-Structure 1.1\nDeclare \"k\" \"varying float[2]\"\n"
      "# a plain comment is dropped\nArchiveRecord \"comment\" \"kept\"\n"
      "ArchiveRecord \"structure\" \"two\\nlines\"");
  EXPECT_EQ(out,
            "##RenderMan RIB-Structure 1.1\n"
            "Declare \"k\" \"varying float[2]\"\n"
            "ArchiveRecord \"comment\" \"kept\"\n"
            "ArchiveRecord \"structure\" \"two\\nlines\"\n");
}

TEST(Writer, StringEscapes) {
  std::string out;
  AppendQuoted(&out, std::string("a\"b\\c\nd\te\x01\x7f\xc3\xa9", 13));
  EXPECT_EQ(out, "\"a\\\"b\\\\c\\nd\\te\\001\\177\xc3\xa9\"");
}

TEST(Writer, FloatsAreShortestAndExact) {
  auto text = [](float f) {
    std::string s;
    AppendFloat(&s, f);
    return s;
  };
  EXPECT_EQ(text(0.5f), "0.5");
  EXPECT_EQ(text(0.1f), "0.1");
  EXPECT_EQ(text(1.0f), "1");
  EXPECT_EQ(text(-2.25f), "-2.25");
  EXPECT_EQ(text(1e20f), "1e+20");
  EXPECT_EQ(text(1.0f / 3.0f), "0.33333334");
  EXPECT_EQ(text(-0.0f), "-0");
  // Random bit patterns read back bit for bit through the parser.
  std::mt19937 rng(12345);
  std::string rib = "Color [";
  std::vector<float> values;
  while (values.size() < 3000) {
    uint32_t bits = rng();
    float f;
    std::memcpy(&f, &bits, sizeof f);
    if (!std::isfinite(f)) continue;
    values.push_back(f);
    rib += text(f) + " ";
  }
  rib += "]";
  // Read them back as the P of a 1000-point polygon.
  std::string poly = "Polygon \"P\" " + rib.substr(6);
  test::ParseResult p = test::Parse(poly);
  ASSERT_TRUE(p.ok) << p.diagnostics[0];
  const std::vector<float>& parsed = p.requests.at(0).params.at(0).floats;
  ASSERT_EQ(parsed.size(), values.size());
  for (size_t i = 0; i < values.size(); ++i)
    ASSERT_EQ(std::memcmp(&parsed[i], &values[i], sizeof(float)), 0) << text(values[i]);
}

// catrib of the text, then catrib of that, must be identical and error-free.
void ExpectRoundTrip(const std::string& text, const std::string& label) {
  int errors1 = 0, errors2 = 0;
  std::string once = CatRib(text, &errors1);
  std::string twice = CatRib(once, &errors2);
  EXPECT_EQ(errors2, 0) << label << "\n" << once;
  EXPECT_EQ(once, twice) << label;
}

TEST(Writer, RoundTripOfSampleStrings) {
  const char* samples[] = {
      "version 3.03\nFormat 640 480 1\nDisplay \"out.exr\" \"openexr\" \"rgba\" \"quantize\" [0 "
      "255 0 255]\nProjection \"perspective\" \"fov\" 45\nWorldBegin\nWorldEnd",
      "Surface \"paintedplastic\" \"texturename\" \"a \\\"b\\\" \\\\c\\n\" \"Kd\" [0.123456789]",
      "Declare \"foo\" \"uniform color\"\nSurface \"s\" \"foo\" [0.1 0.2 0.3]",
      "Basis \"catmull-rom\" 1 [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] 2",
      "Curves \"cubic\" [4] \"nonperiodic\" \"P\" [0 0 0 1 1 1 2 2 2 3 3 3] \"width\" [0.1 0.2]",
      "SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"crease\"] [2 1] [0 1] [3] \"P\" [0 0 0 "
      "1 0 0 1 1 0 0 1 0]",
      "SubdivisionMesh \"loop\" [3] [0 1 2] \"P\" [0 0 0 1 0 0 0 1 0]",
      "NuPatch 2 2 [0 0 1 1] 0 1 2 2 [0 0 1 1] 0 1 \"Pw\" [0 0 0 1 1 0 0 1 0 1 0 1 1 1 0 1]",
      "ArchiveBegin \"a\"\nSphere 1 -1 1 360\nArchiveEnd\nReadArchive \"a\"\nReadArchive \"a\"",
      "ObjectBegin 1\nSphere 1 -1 1 360\nObjectEnd\nObjectInstance 1\nObjectBegin \"named\"\n"
      "ObjectEnd",
      "MotionBegin [0 1]\nTranslate 0 0 0\nTranslate 1 0 0\nMotionEnd",
      "ColorSamples [1 1 1] [1 1 1]\nColor [0.5]\nSurface \"s\" \"uniform color c\" [0.25]",
      "Option \"searchpath\" \"shader\" [\"a:&\"]\nAttribute \"identifier\" \"name\" \"x\"",
      "Procedural \"DelayedReadArchive\" [\"x.rib\"] [-1 1 -1 1 -1 1]\nGeometry \"teapot\"",
      "Blobby 1 [1001 0] [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [\"\"]",
      "Polygon \"P\" [1e-30 3.4028235e38 -1.17549435e-38 1.4e-45 0.1 7]",
      "LightSource \"pointlight\" 1 \"intensity\" 3\nIlluminate 1 0\nFrameBegin 2\nFrameEnd",
      "Hider \"hidden\" \"jitter\" 1\nPixelFilter \"gaussian\" 2 2\nExposure 1 2.2",
      "##RenderMan RIB\nWorldBegin ## not a structure comment at start of line\nWorldEnd",
      "Polygon \"P\" [0 0 0\n## mid-request\n1 0 0 1 1 0]",
      "Attribute \"user\" \"uniform string s\" [\"\\001\\177\\303\\251\"]",
      "Transform 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nTranslate [-0 -0.0 0]",
  };
  for (const char* s : samples) ExpectRoundTrip(s, s);
}

TEST(Writer, RoundTripKeepsRequestsEquivalent) {
  // The canonical text parses to the same requests as the original.
  std::string original =
      "Surface \"plastic\" \"Kd\" .5 \"uniform float[2] pair\" [1 2]\n"
      "PointsPolygons [3] [0 1 2] \"P\" [0 0 0 1 0 0 1 1 0] \"st\" [0 0 1 0 1 1]";
  test::ParseResult a = test::Parse(original);
  test::ParseResult b = test::Parse(CatRib(original));
  ASSERT_TRUE(a.ok);
  ASSERT_TRUE(b.ok);
  ASSERT_EQ(a.requests.size(), b.requests.size());
  for (size_t i = 0; i < a.requests.size(); ++i) {
    const Request& x = a.requests[i];
    const Request& y = b.requests[i];
    EXPECT_EQ(x.id, y.id);
    ASSERT_EQ(x.args.size(), y.args.size());
    for (size_t k = 0; k < x.args.size(); ++k) {
      EXPECT_EQ(x.args[k].kind, y.args[k].kind);
      EXPECT_EQ(x.args[k].floats, y.args[k].floats);
      EXPECT_EQ(x.args[k].ints, y.args[k].ints);
      EXPECT_EQ(x.args[k].strings, y.args[k].strings);
    }
    ASSERT_EQ(x.params.size(), y.params.size());
    for (size_t k = 0; k < x.params.size(); ++k) {
      EXPECT_EQ(x.params[k].name, y.params[k].name);
      EXPECT_EQ(x.params[k].decl.ToString(), y.params[k].decl.ToString());
      EXPECT_EQ(x.params[k].floats, y.params[k].floats);
    }
  }
}

TEST(Writer, RoundTripOfEveryRibFileInTheTree) {
  namespace fs = std::filesystem;
  int files = 0;
  for (const char* sub : {"scenes", "tests"}) {
    fs::path root = fs::path(REYES_SOURCE_DIR) / sub;
    if (!fs::exists(root)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      if (!entry.is_regular_file() || entry.path().extension() != ".rib") continue;
      // Archives are resolved next to the file: parse it as a file.
      std::string once, twice;
      CollectingSink sink1, sink2;
      {
        Writer writer(&once);
        ParseOptions options;
        options.keepStructureComments = true;
        Parser parser(writer, sink1, options);
        parser.ParseFile(entry.path().string());
      }
      {
        Writer writer(&twice);
        ParseOptions options;
        options.keepStructureComments = true;
        Parser parser(writer, sink2, options);
        parser.ParseString(once, "once.rib");
      }
      EXPECT_EQ(sink2.ErrorCount(), 0) << entry.path();
      EXPECT_EQ(once, twice) << entry.path();
      ++files;
    }
  }
  EXPECT_GT(files, 0) << "no .rib files found under " << REYES_SOURCE_DIR;
}

TEST(Writer, WritesToAFile) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Writer writer(f);
    CollectingSink sink;
    Parser parser(writer, sink);
    ASSERT_TRUE(parser.ParseString("WorldBegin\nSphere 1 -1 1 360\nWorldEnd", "f.rib"));
  }
  std::rewind(f);
  char buf[256] = {};
  size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  EXPECT_EQ(std::string(buf, n), "WorldBegin\nSphere 1 -1 1 360\nWorldEnd\n");
}

}  // namespace
}  // namespace rib

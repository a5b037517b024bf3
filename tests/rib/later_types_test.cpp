// RIB of older and later releases in the parser: the requests of later
// releases parse with their arguments, the types of later releases are read
// as the type holding the same values, and Option/Attribute/Hider names
// given another kind of value than their declaration are converted where
// legacy_values.def documents the meaning, else dropped with a warning.

#include <gtest/gtest.h>

#include <algorithm>

#include "rib/declarations.h"
#include "tests/rib/rib_test_util.h"

namespace rib {
namespace {

using test::Parse;
using test::ParseResult;

int Count(const ParseResult& r, const std::string& text) {
  return static_cast<int>(std::count_if(r.diagnostics.begin(), r.diagnostics.end(), [&](const std::string& l) {
    return l.find(text) != std::string::npos;
  }));
}

std::string All(const ParseResult& r) {
  std::string s;
  for (const std::string& l : r.diagnostics) s += l + "\n";
  return s;
}

TEST(LaterRequests, AreInTheTableAndKnownAsLater) {
  for (const char* name : {"Bxdf", "Pattern", "Integrator", "Light", "Shader", "ShaderLayer",
                           "ConnectShaderLayers", "Resource", "GeometricRepresentation",
                           "IfBegin", "ElseIf", "Else", "IfEnd", "DisplayFilter", "SampleFilter",
                           "Procedural2", "Volume", "EditWorldBegin", "MakeBrickMap"}) {
    RequestId id;
    ASSERT_TRUE(FindRequest(name, &id)) << name;
    EXPECT_TRUE(IsLaterRelease(id)) << name;
  }
  RequestId id;
  ASSERT_TRUE(FindRequest("Surface", &id));
  EXPECT_FALSE(IsLaterRelease(id));
  EXPECT_TRUE(LaterReleaseConsequence(id).empty());
  ASSERT_TRUE(FindRequest("Bxdf", &id));
  EXPECT_EQ(LaterReleaseConsequence(id), "surfaces keep their Surface shader");
  EXPECT_FALSE(IsLaterRelease(RequestId::Count));
}

TEST(LaterRequests, ParseWithTheirArgumentsAndKeepTheStreamInSync) {
  ParseResult r = Parse(
      "Bxdf \"PxrSurface\" \"s1\" \"reference color diffuseColor\" [\"tex:resultRGB\"] \"float diffuseGain\" [1]\n"
      "ConnectShaderLayers \"surface\" \"a\" \"out\" \"b\" \"in\"\n"
      "Volume \"box\" [-1 1 -1 1 -1 1] [4 4 4] \"varying float density\" [1]\n"
      "IfBegin \"$user:pass == 'beauty'\"\nElse\nIfEnd\n"
      "Sphere 1 -1 1 360\n");
  EXPECT_EQ(r.errors, 0) << All(r);
  ASSERT_EQ(r.requests.size(), 7u);
  EXPECT_EQ(r.requests[0].params.size(), 2u);
  EXPECT_EQ(r.requests[0].params[0].decl.type, DataType::String);
  EXPECT_EQ(r.requests[0].params[0].strings, std::vector<std::string>{"tex:resultRGB"});
  EXPECT_EQ(r.requests[1].args.size(), 5u);
  EXPECT_EQ(r.requests[6].id, RequestId::Sphere);
  EXPECT_EQ(Count(r, "the type \"reference color\" (a connection to a pattern's output) is read as a string"), 1)
      << All(r);
}

TEST(LaterRequests, MissingArgumentsAreAnErrorAtTheLine) {
  ParseResult r = Parse("Sphere 1 -1 1 360\nBxdf \"PxrDiffuse\"\nSphere 1 -1 1 360\n");
  EXPECT_EQ(r.errors, 1);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_NE(r.diagnostics[0].find("test.rib:2: error: Bxdf: missing argument 2"), std::string::npos)
      << All(r);
  EXPECT_EQ(r.requests.size(), 2u);
}

// PRMan 13's HierarchicalSubdivisionMesh is a request of its own (not a
// later one skipped): it needs the tags' string arguments, and its nargs
// holds three counts a tag, checked like SubdivisionMesh's.
TEST(HierarchicalSubdivisionMesh, ParsesWithStringArgumentsAndChecksItsNargs) {
  const std::string mesh = "HierarchicalSubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] ";
  const std::string P = " \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n";
  ParseResult good = Parse(mesh + "[\"crease\" \"vertexedit\"] [2 1 0  3 3 3] [0 1  1 2 0] [3  0 0.25 0] "
                                  "[\"P\" \"value\" \"add\"]" + P);
  EXPECT_EQ(good.errors, 0) << All(good);
  ASSERT_EQ(good.requests.size(), 1u);
  EXPECT_EQ(good.requests[0].id, RequestId::HierarchicalSubdivisionMesh);
  EXPECT_FALSE(IsLaterRelease(RequestId::HierarchicalSubdivisionMesh));
  ASSERT_EQ(good.requests[0].args.size(), 8u);
  EXPECT_EQ(good.requests[0].args[7].strings, (std::vector<std::string>{"P", "value", "add"}));

  ParseResult pairs = Parse("Sphere 1 -1 1 360\n" + mesh + "[\"crease\"] [2 1] [0 1] [3] []" + P);
  EXPECT_EQ(Count(pairs, "test.rib:2: error: HierarchicalSubdivisionMesh"), 1) << All(pairs);
  EXPECT_EQ(Count(pairs, "nargs has 2 entries, expected 3 per tag (3)"), 1) << All(pairs);

  ParseResult noStrings = Parse(mesh + "[\"crease\"] [2 1 0] [0 1] [3]" + P);
  EXPECT_EQ(noStrings.errors, 1) << All(noStrings);
}

TEST(LaterTypes, MpointIsAMatrixWithOneWarningPerRender) {
  ParseResult r = Parse(
      "Declare \"xf\" \"constant mpoint\"\n"
      "Declare \"xg\" \"mpoint\"\n"
      "Blobby 1 [1001 0] [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [\"\"] \"xf\" [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1]\n"
      "WorldBegin\nWorldEnd\n"
      "Blobby 1 [1001 0] [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [\"\"] \"constant mpoint m\" [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1]\n");
  EXPECT_EQ(r.errors, 0) << All(r);
  EXPECT_EQ(Count(r, "the type \"mpoint\" (a Blobby element's matrix) is read as a matrix"), 2) << All(r);
  EXPECT_EQ(Count(r, "test.rib:1: warning: Declare 'xf': the type \"mpoint\""), 1) << All(r);
  EXPECT_EQ(Count(r, "test.rib:6: warning: Blobby: parameter 'm': the type \"mpoint\""), 1) << All(r);
  ASSERT_EQ(r.requests.size(), 6u);
  ASSERT_EQ(r.requests[2].params.size(), 1u);
  EXPECT_EQ(r.requests[2].params[0].decl.type, DataType::Matrix);
  EXPECT_EQ(r.requests[2].params[0].floats.size(), 16u);
}

TEST(LaterTypes, ReadAsTheTypeHoldingTheSameValues) {
  struct Case {
    const char* text;
    DataType type;
  };
  for (const Case& c : std::vector<Case>{{"uniform mpoint", DataType::Matrix},
                                         {"bool", DataType::Integer},
                                         {"shader", DataType::String},
                                         {"reference color", DataType::String},
                                         {"uniform reference float", DataType::String}}) {
    Declaration d;
    std::string error, note;
    ASSERT_TRUE(ParseDeclaration(c.text, &d, nullptr, &error, &note)) << c.text << ": " << error;
    EXPECT_EQ(d.type, c.type) << c.text;
    EXPECT_FALSE(note.empty()) << c.text;
  }
  Declaration d;
  std::string error, note;
  EXPECT_FALSE(ParseDeclaration("reference", &d, nullptr, &error, &note));
  EXPECT_FALSE(ParseDeclaration("reference blob", &d, nullptr, &error, &note));
  EXPECT_FALSE(ParseDeclaration("mpointy", &d, nullptr, &error, &note));
  ASSERT_TRUE(ParseDeclaration("varying color", &d, nullptr, &error, &note));
  EXPECT_TRUE(note.empty());
}

TEST(OtherTypedValues, DocumentedOlderStringsAreConverted) {
  ParseResult r = Parse(
      "Attribute \"visibility\" \"transmission\" \"opaque\"\n"
      "Attribute \"visibility\" \"transmission\" [\"transparent\"] \"camera\" [1]\n"
      "Attribute \"visibility\" \"string transmission\" [\"Os\"]\n"
      "Attribute \"visibility\" \"transmission\" \"shader\"\n");
  EXPECT_EQ(r.errors, 0) << All(r);
  EXPECT_TRUE(r.diagnostics.empty()) << All(r);
  ASSERT_EQ(r.requests.size(), 4u);
  const int expected[] = {1, 0, 1, 1};
  for (size_t i = 0; i < 4; ++i) {
    const Parameter* p = r.requests[i].Find("transmission");
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(p->decl.type, DataType::Integer);
    EXPECT_EQ(p->ints, std::vector<int>{expected[i]}) << i;
    EXPECT_TRUE(p->strings.empty());
  }
  EXPECT_EQ(r.requests[1].Find("camera")->ints, std::vector<int>{1});
}

TEST(OtherTypedValues, AnyOtherKindIsDroppedWithOneWarningAndTheRequestGoesOn) {
  ParseResult r = Parse(
      "Attribute \"visibility\" \"transmission\" \"halfway\" \"camera\" [0]\n"  // 1
      "Attribute \"visibility\" \"transmission\" \"halfway\"\n"                 // 2
      "Attribute \"identifier\" \"name\" [3]\n"                                  // 3
      "Option \"limits\" \"bucketsize\" \"big\" \"gridsize\" [64]\n"             // 4
      "Hider \"hidden\" \"jitter\" [\"yes\"]\n"                                  // 5
      "WorldBegin\nWorldEnd\n"                                                   // 6-7
      "Attribute \"identifier\" \"name\" [4]\n");                                // 8
  EXPECT_EQ(r.errors, 0) << All(r);
  EXPECT_EQ(Count(r, "test.rib:1: warning: Attribute \"visibility\": parameter 'transmission' is declared "
                     "\"uniform integer\" but given strings; ignored"),
            1)
      << All(r);
  EXPECT_EQ(Count(r, "test.rib:3: warning: Attribute \"identifier\": parameter 'name' is declared \"uniform "
                     "string\" but given numbers; ignored"),
            1)
      << All(r);
  EXPECT_EQ(Count(r, "test.rib:4: warning: Option \"limits\": parameter 'bucketsize' is declared \"uniform "
                     "integer[2]\" but given strings"),
            1)
      << All(r);
  EXPECT_EQ(Count(r, "test.rib:5: warning: Hider \"hidden\": parameter 'jitter'"), 1) << All(r);
  EXPECT_EQ(Count(r, "test.rib:8: warning: Attribute \"identifier\": parameter 'name'"), 1) << All(r);
  EXPECT_EQ(r.diagnostics.size(), 5u) << All(r);
  ASSERT_EQ(r.requests.size(), 8u);
  ASSERT_EQ(r.requests[0].params.size(), 1u);
  EXPECT_EQ(r.requests[0].params[0].name, "camera");
  EXPECT_TRUE(r.requests[1].params.empty());
  ASSERT_EQ(r.requests[3].params.size(), 1u);
  EXPECT_EQ(r.requests[3].params[0].name, "gridsize");
  EXPECT_EQ(r.requests[3].params[0].ints, std::vector<int>{64});
}

TEST(OtherTypedValues, MalformedValuesStayErrors) {
  // Numbers and strings in one array, a fraction for an integer, a wrong count.
  ParseResult r = Parse("Attribute \"visibility\" \"camera\" [1 \"a\"]\n"
                        "Attribute \"visibility\" \"camera\" [1.5]\n"
                        "Option \"limits\" \"bucketsize\" [16]\n"
                        "Sphere 1 -1 1 360\n");
  EXPECT_EQ(r.errors, 3) << All(r);
  EXPECT_EQ(Count(r, "test.rib:1: error:"), 1) << All(r);
  EXPECT_EQ(Count(r, "test.rib:2: error: Attribute: parameter 'camera': expected an integer, found number 1.5"), 1)
      << All(r);
  EXPECT_EQ(Count(r, "test.rib:3: error:"), 1) << All(r);
  ASSERT_FALSE(r.requests.empty());
  EXPECT_EQ(r.requests.back().id, RequestId::Sphere);
}

TEST(OtherTypedValues, ConvertLegacyValueReadsTheTable) {
  int v = -1;
  EXPECT_TRUE(ConvertLegacyValue("Attribute", "visibility", "transmission", "opaque", &v));
  EXPECT_EQ(v, 1);
  EXPECT_TRUE(ConvertLegacyValue("Attribute", "visibility", "transmission", "transparent", &v));
  EXPECT_EQ(v, 0);
  EXPECT_FALSE(ConvertLegacyValue("Attribute", "visibility", "transmission", "Opaque", &v));
  EXPECT_FALSE(ConvertLegacyValue("Option", "visibility", "transmission", "opaque", &v));
}

}  // namespace
}  // namespace rib

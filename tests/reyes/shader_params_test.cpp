// Shader parameters typed by the shader itself: RIB text through the parser
// into the Context, with shaders found by name in the shader search path
// (.sl compiled on demand, .slo read), as PRMan types an undeclared
// parameter of Surface, Displacement, LightSource, ... from the shader.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "slvm/compiler/compiler.h"
#include "slvm/slo.h"
#include "tests/reyes/parsed_rib.h"

namespace reyes {
namespace {

using Parsed = testing::ParsedRib;

/// A fresh directory under the test's temporary directory.
std::string MakeDir(const std::string& name) {
  std::string dir = ::testing::TempDir() + "/shader_params_" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// Compiles `source` and writes it as DIR/NAME.slo, as slc would.
void WriteSlo(const std::string& dir, const std::string& name, const std::string& source) {
  slvm::compiler::CompileResult r = slvm::compiler::CompileSource(source, name + ".sl");
  ASSERT_TRUE(r.ok) << r.diagnostics.Format();
  ASSERT_EQ(r.programs.size(), 1u);
  std::string error;
  ASSERT_TRUE(slvm::SaveSlo(r.programs[0], dir + "/" + name + ".slo", &error)) << error;
}

void Parse(Parsed& out, const std::string& shaderPath, const std::string& text) {
  ContextOptions options;
  options.defaultSearchPaths["shader"] = shaderPath;
  testing::ParseRib(out, text, options);
}

const rib::Parameter* Find(const rib::ParamList& params, const std::string& name) {
  for (const rib::Parameter& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

/// The floats of `name` in `params` (none when it is missing).
std::vector<float> FloatsOf(const rib::ParamList& params, const std::string& name) {
  const rib::Parameter* p = Find(params, name);
  return p ? p->floats : std::vector<float>{};
}

/// The strings of `name` in `params` (none when it is missing).
std::vector<std::string> StringsOf(const rib::ParamList& params, const std::string& name) {
  const rib::Parameter* p = Find(params, name);
  return p ? p->strings : std::vector<std::string>{};
}

/// The declaration of `name` in `params` as RIB text, or "(missing)".
std::string DeclOf(const rib::ParamList& params, const std::string& name) {
  const rib::Parameter* p = Find(params, name);
  return p ? p->decl.ToString() : "(missing)";
}

const char* kDisplacement =
    "displacement mydisp(float amount = 0.1; varying float bumpiness = 0;\n"
    "                    string label = \"\"; float weights[3] = {0, 0, 0};\n"
    "                    color tint = 1; point centre = 0; matrix frame = 1;)\n"
    "{ P += amount * normalize(N); }\n";

/// Parses `text` with kDisplacement as DIR/mydisp.sl on the shader path.
void ParseWithMydisp(Parsed& out, const std::string& dirName, const std::string& text) {
  std::string dir = MakeDir(dirName);
  WriteFile(dir + "/mydisp.sl", kDisplacement);
  Parse(out, dir, text);
}

/// The displacement parameters bound to the first primitive of the first scene.
const rib::ParamList& DisplacementParams(const Parsed& p) {
  static const rib::ParamList none;
  if (p.scenes.empty() || p.scenes[0]->primitives.empty()) return none;
  const auto& binding = p.scenes[0]->primitives[0].attributes->displacement;
  return binding ? binding->params : none;
}

TEST(ShaderParams, UndeclaredParametersTakeTheTypesTheShaderDeclares) {
  Parsed p;
  ParseWithMydisp(p, "types",
                  "WorldBegin\n"
                  "Displacement \"mydisp\" \"amount\" [0.2] \"bumpiness\" [0.5] \"label\" \"x\"\n"
                  "  \"weights\" [1 2 3] \"tint\" [1 0 0] \"centre\" [1 2 3]\n"
                  "  \"frame\" [1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1]\n"
                  "Sphere 1 -1 1 360\nWorldEnd\n");
  EXPECT_TRUE(p.sink.lines.empty()) << p.All();
  const rib::ParamList& params = DisplacementParams(p);
  ASSERT_EQ(params.size(), 7u);
  EXPECT_EQ(DeclOf(params, "amount"), "uniform float");
  EXPECT_EQ(DeclOf(params, "bumpiness"), "varying float");
  EXPECT_EQ(DeclOf(params, "label"), "uniform string");
  EXPECT_EQ(DeclOf(params, "weights"), "uniform float[3]");
  EXPECT_EQ(DeclOf(params, "tint"), "uniform color");
  EXPECT_EQ(DeclOf(params, "centre"), "uniform point");
  EXPECT_EQ(DeclOf(params, "frame"), "uniform matrix");
  for (const rib::Parameter& param : params) EXPECT_TRUE(param.declared) << param.name;
  EXPECT_EQ(FloatsOf(params, "amount"), std::vector<float>{0.2f});
  EXPECT_EQ(StringsOf(params, "label"), std::vector<std::string>{"x"});
  EXPECT_EQ(FloatsOf(params, "weights"), (std::vector<float>{1, 2, 3}));
}

TEST(ShaderParams, EveryShaderRequestIsTyped) {
  std::string dir = MakeDir("requests");
  WriteFile(dir + "/mysurf.sl", "surface mysurf(color tint = 1;) { Ci = tint; Oi = 1; }\n");
  WriteFile(
      dir + "/mylight.sl",
      "light mylight(float brightness = 1;) { illuminate(point(0, 0, 0)) { Cl = brightness; } }\n");
  WriteFile(dir + "/myfog.sl", "volume myfog(float thickness = 1;) { Ci *= thickness; }\n");
  WriteFile(dir + "/myimager.sl", "imager myimager(float gain2 = 1;) { Ci *= gain2; }\n");
  WriteFile(dir + "/mydisp.sl", kDisplacement);
  Parsed p;
  Parse(p, dir,
        "Imager \"myimager\" \"gain2\" [2]\n"
        "WorldBegin\n"
        "LightSource \"mylight\" 1 \"brightness\" [2]\n"
        "AttributeBegin\n"
        "AreaLightSource \"mylight\" 2 \"brightness\" [3]\n"
        "AttributeEnd\n"
        "Surface \"mysurf\" \"tint\" [0 1 0]\n"
        "Displacement \"mydisp\" \"amount\" [0.5]\n"
        "Atmosphere \"myfog\" \"thickness\" [0.25]\n"
        "Interior \"myfog\" \"thickness\" [0.5]\n"
        "Exterior \"myfog\" \"thickness\" [0.75]\n"
        "Sphere 1 -1 1 360\nWorldEnd\n");
  EXPECT_EQ(p.sink.ErrorCount(), 0) << p.All();
  EXPECT_EQ(p.Mentions("undeclared"), 0) << p.All();
  ASSERT_EQ(p.scenes.size(), 1u);
  const Scene& s = *p.scenes[0];
  ASSERT_TRUE(s.options.imager);
  EXPECT_EQ(DeclOf(s.options.imager->params, "gain2"), "uniform float");
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(DeclOf(s.lights[0].shader.params, "brightness"), "uniform float");
  EXPECT_EQ(DeclOf(s.lights[1].shader.params, "brightness"), "uniform float");
  EXPECT_EQ(FloatsOf(s.lights[1].shader.params, "brightness"), std::vector<float>{3});
  ASSERT_EQ(s.primitives.size(), 1u);
  const Attributes& a = *s.primitives[0].attributes;
  ASSERT_TRUE(a.surface && a.displacement && a.atmosphere && a.interior && a.exterior);
  EXPECT_EQ(DeclOf(a.surface->params, "tint"), "uniform color");
  EXPECT_EQ(DeclOf(a.displacement->params, "amount"), "uniform float");
  EXPECT_EQ(FloatsOf(a.atmosphere->params, "thickness"), std::vector<float>{0.25f});
  EXPECT_EQ(FloatsOf(a.interior->params, "thickness"), std::vector<float>{0.5f});
  EXPECT_EQ(FloatsOf(a.exterior->params, "thickness"), std::vector<float>{0.75f});
}

TEST(ShaderParams, CompiledShadersAreReadAndTheSloComesFirst) {
  // twin.slo declares a color, twin.sl beside it a float: NAME.slo is the
  // one the renderer uses, so the parameter is a color.
  std::string dir = MakeDir("slo");
  WriteSlo(dir, "twin", "surface twin(color amount = 1;) { Ci = amount; Oi = 1; }\n");
  WriteFile(dir + "/twin.sl", "surface twin(float amount = 1;) { Ci = amount; Oi = 1; }\n");
  WriteSlo(dir, "onlyslo",
           "surface onlyslo(string mapname2 = \"\"; float k[2] = {0, 0};) { Ci = k[0]; }\n");
  Parsed p;
  Parse(p, dir,
        "WorldBegin\nAttributeBegin\nSurface \"twin\" \"amount\" [1 0.5 0]\nSphere 1 -1 1 "
        "360\nAttributeEnd\n"
        "Surface \"onlyslo\" \"mapname2\" [\"a.tx\"] \"k\" [3 4]\nSphere 1 -1 1 360\nWorldEnd\n");
  EXPECT_TRUE(p.sink.lines.empty()) << p.All();
  ASSERT_EQ(p.scenes.size(), 1u);
  ASSERT_EQ(p.scenes[0]->primitives.size(), 2u);
  const rib::ParamList& twin = p.scenes[0]->primitives[0].attributes->surface->params;
  EXPECT_EQ(DeclOf(twin, "amount"), "uniform color");
  EXPECT_EQ(FloatsOf(twin, "amount"), (std::vector<float>{1, 0.5f, 0}));
  const rib::ParamList& only = p.scenes[0]->primitives[1].attributes->surface->params;
  EXPECT_EQ(DeclOf(only, "mapname2"), "uniform string");
  EXPECT_EQ(DeclOf(only, "k"), "uniform float[2]");
}

TEST(ShaderParams, DeclareAndInlineDeclarationsStillWin) {
  Parsed p;
  ParseWithMydisp(p, "win",
                  "Declare \"amount\" \"uniform color\"\nWorldBegin\n"
                  "Displacement \"mydisp\" \"amount\" [1 2 3] \"point tint\" [4 5 6]\n"
                  "Sphere 1 -1 1 360\nWorldEnd\n");
  EXPECT_TRUE(p.sink.lines.empty()) << p.All();
  const rib::ParamList& params = DisplacementParams(p);
  EXPECT_EQ(DeclOf(params, "amount"), "uniform color");
  EXPECT_EQ(DeclOf(params, "tint"), "uniform point");
}

TEST(ShaderParams, ANameTheShaderDoesNotHaveIsAWarningThatNamesIt) {
  Parsed p;
  ParseWithMydisp(p, "unknown",
                  "WorldBegin\nDisplacement \"mydisp\" \"nosuch\" [1] \"amount\" [0.3]\n"
                  "Sphere 1 -1 1 360\nWorldEnd\n");
  EXPECT_EQ(p.sink.ErrorCount(), 0) << p.All();
  ASSERT_EQ(p.sink.WarningCount(), 1) << p.All();
  EXPECT_EQ(p.sink.lines[0].rfind("scene.rib:2: warning:", 0), 0u) << p.sink.lines[0];
  EXPECT_NE(p.sink.lines[0].find("'nosuch'"), std::string::npos) << p.sink.lines[0];
  EXPECT_NE(p.sink.lines[0].find("\"mydisp\""), std::string::npos) << p.sink.lines[0];
  const rib::ParamList& params = DisplacementParams(p);
  ASSERT_EQ(params.size(), 1u);
  EXPECT_EQ(params[0].name, "amount");
}

TEST(ShaderParams, AValueThatDoesNotFitTheShadersDeclarationIsALocatedError) {
  Parsed p;
  ParseWithMydisp(p, "mismatch",
                  "WorldBegin\n"
                  "Displacement \"mydisp\" \"amount\" \"high\"\n"  // a string for a float
                  "Displacement \"mydisp\" \"tint\" [1 0]\n"       // two numbers for a color
                  "Displacement \"mydisp\" \"label\" [1]\n"        // a number for a string
                  "Displacement \"mydisp\" \"weights\" [1 2] \"amount\" [0.4]\n"  // 2 of float[3]
                  "Sphere 1 -1 1 360\nWorldEnd\n");
  ASSERT_EQ(p.sink.ErrorCount(), 4) << p.All();
  ASSERT_EQ(p.sink.lines.size(), 4u) << p.All();
  const char* names[] = {"'amount'", "'tint'", "'label'", "'weights'"};
  const char* decls[] = {"uniform float", "uniform color", "uniform string", "uniform float[3]"};
  for (int i = 0; i < 4; ++i) {
    const std::string& line = p.sink.lines[static_cast<size_t>(i)];
    EXPECT_EQ(line.rfind("scene.rib:" + std::to_string(i + 2) + ": error: Displacement:", 0), 0u)
        << line;
    EXPECT_NE(line.find(names[i]), std::string::npos) << line;
    EXPECT_NE(line.find(decls[i]), std::string::npos) << line;
  }
  // The bad parameter is dropped; the request and its good parameters stay.
  const rib::ParamList& params = DisplacementParams(p);
  ASSERT_EQ(params.size(), 1u);
  EXPECT_EQ(params[0].name, "amount");
  EXPECT_EQ(params[0].floats, std::vector<float>{0.4f});
}

TEST(ShaderParams, WithoutTheShaderAnUndeclaredParameterIsAnErrorNamingBoth) {
  std::string dir = MakeDir("missing");
  Parsed p;
  Parse(
      p, dir,
      "WorldBegin\nSurface \"nowhere\" \"amount\" [1] \"Kd\" [0.5]\nSphere 1 -1 1 360\nWorldEnd\n");
  ASSERT_EQ(p.sink.ErrorCount(), 1) << p.All();
  EXPECT_EQ(p.sink.lines[0].rfind("scene.rib:2: error: Surface:", 0), 0u) << p.sink.lines[0];
  EXPECT_NE(p.sink.lines[0].find("'amount'"), std::string::npos) << p.sink.lines[0];
  EXPECT_NE(p.sink.lines[0].find("\"nowhere\""), std::string::npos) << p.sink.lines[0];
  const rib::ParamList& params = p.scenes[0]->primitives[0].attributes->surface->params;
  ASSERT_EQ(params.size(), 1u);  // Kd is predeclared and stays
  EXPECT_EQ(params[0].name, "Kd");
}

TEST(ShaderParams, TheShaderSearchPathOptionIsFollowed) {
  std::string elsewhere = MakeDir("elsewhere");
  WriteFile(elsewhere + "/mydisp.sl", kDisplacement);
  Parsed p;
  Parse(p, MakeDir("empty"),
        "Option \"searchpath\" \"shader\" [\"" + elsewhere +
            ":&\"]\nWorldBegin\n"
            "Displacement \"mydisp\" \"amount\" [0.2]\nSphere 1 -1 1 360\nWorldEnd\n");
  EXPECT_TRUE(p.sink.lines.empty()) << p.All();
  EXPECT_EQ(DeclOf(DisplacementParams(p), "amount"), "uniform float");
}

}  // namespace
}  // namespace reyes

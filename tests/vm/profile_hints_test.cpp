// The shader profile's hints (slvm/hints.def): for each kind a shader
// where the hint must appear, with its measured share checked against a
// count derived by hand, and shaders where it must not (no false hints).

#include "vm_test_util.h"

#include "slvm/slo.h"
#include "slvm/vm/profile_hints.h"

#include <algorithm>

namespace slvm::vm::test {
namespace {

constexpr int kW = 16, kH = 16;

// Profiles one run of a surface shader on a kW x kH grid, with parameter
// values per point when given, and returns the shader's hints: all that
// save anything (the share threshold depends on times, which a loaded
// machine distorts; what must be absent is absent for structural reasons).
std::vector<ProfileHint> Hints(const std::string& src, const std::vector<std::pair<std::string, std::vector<float>>>&
                                                           params = {},
                               int lights = 0) {
    auto sh = Compile(src);
    EXPECT_TRUE(sh);
    if (!sh) return {};
    DefaultRendererServices svc;
    ShadingGrid g(svc);
    SetupGrid(g, kW, kH);
    Profile prof;
    g.options.profile = &prof;
    std::vector<std::unique_ptr<ShaderInstance>> lightInsts;
    std::vector<const ShaderInstance*> lightPtrs;
    for (int k = 0; k < lights; ++k) {
        lightInsts.push_back(std::make_unique<ShaderInstance>(CompileStd("distantlight")));
        lightInsts.back()->Set("to", {float(k), 1, 1});
        lightPtrs.push_back(lightInsts.back().get());
    }
    g.SetLights(lightPtrs);
    ShaderInstance inst(sh);
    for (auto& [name, values] : params) inst.Set(name, values);
    g.SetSurface(&inst);
    std::string error;
    EXPECT_TRUE(g.Run(inst, &error)) << error;
    for (const ShaderProfile& s : prof.shaders)
        if (s.name == "t") return FindHints(s, 0);
    ADD_FAILURE() << "no profile of shader t";
    return {};
}

const ProfileHint* Find(const std::vector<ProfileHint>& hints, HintKind kind) {
    for (const ProfileHint& h : hints)
        if (h.kind == kind) return &h;
    return nullptr;
}

std::vector<float> Ramp(float scale) {
    std::vector<float> v(size_t(kW * kH));
    for (size_t i = 0; i < v.size(); ++i) v[i] = scale * float(i);
    return v;
}

TEST(ProfileHints, VaryingVariableWithUniformValuesCouldBeUniform) {
    // k and everything computed from it on line 5 run per point only
    // because k is declared varying: all of line 5's varying executions
    // (and line 3's) would become uniform.
    auto hints = Hints(R"(surface t(float Kd = 1) {
  float s = 0;
  varying float k = Kd * 0.5;
  uniform float i;
  for (i = 0; i < 40; i += 1) { s += sin(k + i) * cos(k * i); }
  Ci = s;
})");
    const ProfileHint* h = Find(hints, HintKind::uniform_variable);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->subject, "k");
    EXPECT_EQ(h->where.line, 3);
    EXPECT_DOUBLE_EQ(h->share, 1.0);
    EXPECT_GT(h->savedNanoseconds, 0u);
    EXPECT_NE(h->text.find("declare it uniform"), std::string::npos);
    // Its uses are not also reported as uniform values recomputed per point.
    EXPECT_FALSE(Find(hints, HintKind::uniform_recomputed));
    EXPECT_FALSE(Find(hints, HintKind::builtin_uniform_form));
}

TEST(ProfileHints, NoUniformHintForTrulyVaryingOrInferredVariables) {
    // Assigned under a varying condition: varying for real.
    EXPECT_FALSE(Find(Hints(R"(surface t() {
  float s = 0;
  varying float k = 0.5;
  if (u > 0.5) k = 1;
  uniform float i;
  for (i = 0; i < 40; i += 1) { s += sin(k + i); }
  Ci = s;
})"),
                      HintKind::uniform_variable));
    // No storage class: the compiler already infers uniform.
    EXPECT_FALSE(Find(Hints(R"(surface t() {
  float s = 0;
  float k = 0.5;
  uniform float i;
  for (i = 0; i < 40; i += 1) { s += sin(k + i); }
  Ci = s;
})"),
                      HintKind::uniform_variable));
}

TEST(ProfileHints, LoopInvariantExpressionIsHoistable) {
    // a does not depend on i: computed 40 times per entry of the loop.
    auto hints = Hints(R"(surface t() {
  float s = 0;
  uniform float i;
  for (i = 0; i < 40; i += 1) {
    float a = noise(P * 7);
    s += a * i;
  }
  Ci = s;
})");
    const ProfileHint* h = Find(hints, HintKind::loop_invariant);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->subject, "a");
    EXPECT_EQ(h->where.line, 5);
    EXPECT_DOUBLE_EQ(h->share, 1.0 / 40.0);
    EXPECT_NE(h->text.find("loop at line 4"), std::string::npos);
    EXPECT_NE(h->text.find("40.0 times per entry"), std::string::npos);
}

TEST(ProfileHints, IlluminanceInvariantIsHoistable) {
    // normalize(N) is the same for every light; L . Nn is not.
    auto hints = Hints(R"(surface t() {
  color c = 0;
  illuminance (P, N, PI) {
    normal Nn = normalize(N);
    c += Cl * abs(normalize(L) . Nn);
  }
  Ci = c;
})",
                       {}, 4);
    const ProfileHint* h = Find(hints, HintKind::loop_invariant);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->subject, "Nn");
    EXPECT_EQ(h->where.line, 4);
    EXPECT_DOUBLE_EQ(h->share, 1.0 / 4.0);
    EXPECT_NE(h->text.find("illuminance loop at line 3"), std::string::npos);
    for (const ProfileHint& x : hints) EXPECT_NE(x.where.line, 5) << x.text; // nothing on the L line
}

TEST(ProfileHints, NoLoopHintWhenEverythingDependsOnTheLoop) {
    auto hints = Hints(R"(surface t() {
  float s = 0;
  point q = P;
  uniform float i;
  for (i = 0; i < 40; i += 1) {
    s += noise(P * i) + random();
    q += noise(q);
  }
  Ci = s + xcomp(q);
})");
    EXPECT_FALSE(Find(hints, HintKind::loop_invariant));
}

TEST(ProfileHints, BuiltinWithEqualVaryingArgumentsHasAUniformForm) {
    // f is varying but keeps its default, the same at every point.
    const char* src = R"(surface t(varying float f = 0.3) {
  float s = 0;
  uniform float i;
  for (i = 0; i < 30; i += 1) { s += noise(f * 10 + i); }
  Ci = s;
})";
    auto hints = Hints(src);
    const ProfileHint* h = Find(hints, HintKind::builtin_uniform_form);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->subject, "noise");
    EXPECT_EQ(h->where.line, 4);
    EXPECT_NE(h->text.find("30 runs"), std::string::npos); // one varying run per iteration
    // The same shader given a different f at every point: no such hint.
    auto varied = Hints(src, {{"f", Ramp(0.01f)}});
    EXPECT_FALSE(Find(varied, HintKind::builtin_uniform_form));
    EXPECT_FALSE(Find(varied, HintKind::uniform_recomputed));
}

TEST(ProfileHints, UniformValueRecomputedPerPoint) {
    const char* src = R"(surface t(varying float f = 0.3) {
  float s = 0;
  uniform float i;
  for (i = 0; i < 60; i += 1) { s += f * i + f / (i + 1) - f * f; }
  Ci = s;
})";
    auto hints = Hints(src);
    const ProfileHint* h = Find(hints, HintKind::uniform_recomputed);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->where.line, 4);
    EXPECT_FALSE(Find(Hints(src, {{"f", Ramp(0.01f)}}), HintKind::uniform_recomputed));
    // Varying by nature (a global): never a hint, even where the values
    // happen to be equal (v is the same along a row; here one row).
    EXPECT_FALSE(Find(Hints(R"(surface t() {
  float s = 0;
  uniform float i;
  for (i = 0; i < 60; i += 1) { s += zcomp(P) * i + zcomp(P) / (i + 1); }
  Ci = s;
})"),
                      HintKind::uniform_recomputed));
}

TEST(ProfileHints, SparseVaryingIf) {
    // u > 0.9 holds on 2 of the 16 columns (u = 14/15, 1): the then part
    // runs with 2/16 of the points active.
    auto hints = Hints(R"(surface t() {
  float x = u;
  if (u > 0.9) {
    uniform float i;
    for (i = 0; i < 30; i += 1) x += x * 0.5 + i * u - x * x;
  }
  Ci = x;
})");
    const ProfileHint* h = Find(hints, HintKind::sparse_if);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->where.line, 3);
    EXPECT_DOUBLE_EQ(h->share, 2.0 / 16.0);
    EXPECT_NE(h->text.find("12.5% of the grid's points"), std::string::npos);
    // The same work where most points take the branch: no hint.
    EXPECT_FALSE(Find(Hints(R"(surface t() {
  float x = u;
  if (u > 0.3) {
    uniform float i;
    for (i = 0; i < 30; i += 1) x += x * 0.5 + i * u - x * x;
  }
  Ci = x;
})"),
                      HintKind::sparse_if));
}

TEST(ProfileHints, StandardPlasticHasNoHints) {
    DefaultRendererServices svc;
    ShadingGrid g(svc);
    SetupGrid(g, kW, kH);
    Profile prof;
    g.options.profile = &prof;
    ShaderInstance light(CompileStd("distantlight"));
    g.SetLights({&light});
    ShaderInstance inst(CompileStd("plastic"));
    g.SetSurface(&inst);
    std::string error;
    ASSERT_TRUE(g.Run(inst, &error)) << error;
    for (const ShaderProfile& s : prof.shaders) EXPECT_TRUE(FindHints(s, 0).empty()) << s.name;
}

TEST(ProfileHints, HintSitesSurviveTheSloFormat) {
    compiler::CompileResult r = compiler::CompileSource(R"(surface t(float Kd = 1) {
  float s = 0;
  varying float k = Kd * 0.5;
  uniform float i;
  for (i = 0; i < 40; i += 1) { float a = noise(P * 7); s += a * i + k; }
  Ci = s;
})",
                                                        "test.sl");
    ASSERT_TRUE(r.ok);
    const Program& p = r.programs[0];
    ASSERT_GE(p.hints.size(), 2u);
    Program back;
    std::string error;
    ASSERT_TRUE(ReadSlo(WriteSlo(p), back, &error)) << error;
    EXPECT_EQ(back.hints, p.hints);
    // A file without the section reads as having none; a bad pc is refused.
    std::string text = WriteSlo(p);
    std::string without = text.substr(0, text.find("hints ")) + "end\n";
    ASSERT_TRUE(ReadSlo(without, back, &error)) << error;
    EXPECT_TRUE(back.hints.empty());
    std::string bad = text;
    size_t at = bad.find("uniform_variable");
    ASSERT_NE(at, std::string::npos);
    size_t eol = bad.find('\n', at);
    bad.replace(at, eol - at, "uniform_variable 0:3:3 \"k\" -1 1 999999");
    EXPECT_FALSE(ReadSlo(bad, back, &error));
}

} // namespace
} // namespace slvm::vm::test

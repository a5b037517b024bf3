// Generated programs: storage classes, folding, dead code, hoisting,
// globals lists, structured control flow.

#include "slvm/compiler/compiler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using namespace slvm;
using namespace slvm::compiler;

Program CompileOne(const std::string& src, const CompileOptions& opt = {}) {
    auto r = CompileSource(src, "t.sl", opt);
    EXPECT_TRUE(r.ok) << r.diagnostics.Format();
    if (r.programs.empty()) return {};
    std::string err;
    EXPECT_TRUE(r.programs[0].Verify(&err)) << err;
    return r.programs[0];
}

const Register* Named(const Program& p, const std::string& name) {
    for (const auto& r : p.registers)
        if (r.name == name) return &r;
    return nullptr;
}

size_t Count(const Program& p, Opcode op) {
    return size_t(std::count_if(p.code.begin(), p.code.end(), [&](const Instruction& i) { return i.op == op; }));
}

bool Contains(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(Codegen, UniformLoopCounterStaysUniform) {
    Program p = CompileOne(R"(
        surface s(float n = 4) {
            float i;                  /* no storage class: inferred */
            float acc = 0;
            for (i = 0; i < n; i += 1)
                acc += s;
            Ci = acc;
        })");
    ASSERT_NE(Named(p, "i"), nullptr);
    EXPECT_FALSE(Named(p, "i")->varying);
    EXPECT_TRUE(Named(p, "acc")->varying);
    EXPECT_EQ(Count(p, Opcode::loop_), 1u);
    EXPECT_EQ(Count(p, Opcode::looptest_), 1u);
    EXPECT_EQ(Count(p, Opcode::loopnext_), 1u);
    // The loop condition is uniform.
    for (const auto& ins : p.code)
        if (ins.op == Opcode::looptest_) {
            EXPECT_FALSE(p.registers[size_t(ins.args[0])].varying);
        }
}

TEST(Codegen, VaryingConditionMakesAssignedLocalVarying) {
    Program p = CompileOne("surface s() { float k = 0; if (s > 0.5) k = 1; Ci = k; }");
    EXPECT_TRUE(Named(p, "k")->varying);
    EXPECT_EQ(Count(p, Opcode::if_), 1u);
}

TEST(Codegen, ConstantExpressionsFold) {
    Program p = CompileOne(R"(
        surface s() {
            float a = 2 * 3 + 1;
            float b = sqrt(a + 2) * radians(180) / PI;
            color c = color(a, b, 1) * 0.5;
            Ci = c;
        })");
    // Only the store to Ci remains, from a constant.
    ASSERT_EQ(p.code.size(), 1u) << p.Disassemble();
    EXPECT_EQ(p.code[0].op, Opcode::mov_);
    const Register& src = p.registers[size_t(p.code[0].args[1])];
    ASSERT_EQ(src.kind, RegisterKind::Constant);
    ASSERT_EQ(src.value.floats.size(), 3u);
    EXPECT_FLOAT_EQ(src.value.floats[0], 3.5f);
    EXPECT_FLOAT_EQ(src.value.floats[1], 1.5f);
    EXPECT_FLOAT_EQ(src.value.floats[2], 0.5f);
}

TEST(Codegen, ConstantConditionsAndDeadCodeAreRemoved) {
    Program p = CompileOne(R"(
        surface s() {
            float unusedResult = sin(s) * cos(t);   /* never read: removed */
            if (1 > 2) { Ci = 1; } else { Ci = Cs; }
            while (0 > 1) { Oi = 0; }
        })");
    EXPECT_EQ(Count(p, Opcode::if_), 0u) << p.Disassemble();
    EXPECT_EQ(Count(p, Opcode::loop_), 0u) << p.Disassemble();
    EXPECT_EQ(Count(p, Opcode::call_), 0u) << p.Disassemble();
    EXPECT_EQ(p.code.size(), 1u) << p.Disassemble();
    EXPECT_EQ(Named(p, "unusedResult"), nullptr);
    EXPECT_FALSE(Contains(p.globalsRead, "s"));
}

TEST(Codegen, OptimisationsCanBeSwitchedOff) {
    CompileOptions opt;
    opt.optimize = {false, false, false};
    Program p = CompileOne("surface s() { float a = 2 * 3; if (1 > 2) Ci = a; }", opt);
    EXPECT_EQ(Count(p, Opcode::if_), 1u);
    EXPECT_EQ(Count(p, Opcode::mul_), 1u);
}

TEST(Codegen, GlobalsReadAndWrittenAndDerivatives) {
    Program p = CompileOne(R"(
        surface s(float Kd = 1) {
            normal Nf = faceforward(normalize(N), I);
            Ci = Cs * Kd * diffuse(Nf);
            Oi = Os;
        })");
    for (const char* g : {"N", "I", "Cs", "Os", "Ng"}) EXPECT_TRUE(Contains(p.globalsRead, g)) << g;
    EXPECT_FALSE(Contains(p.globalsRead, "s"));
    EXPECT_EQ(p.globalsWritten, (std::vector<std::string>{"Ci", "Oi"}));
    EXPECT_FALSE(p.needsDerivatives);
    Program d = CompileOne("displacement d() { P += 0.1 * calculatenormal(P); N = calculatenormal(P); }");
    EXPECT_TRUE(d.needsDerivatives);
    EXPECT_EQ(d.globalsWritten, (std::vector<std::string>{"N", "P"}));
    Program t = CompileOne("surface s() { Ci = color texture(\"map.tx\"); }");
    EXPECT_TRUE(Contains(t.globalsRead, "s"));
    EXPECT_TRUE(Contains(t.globalsRead, "t"));
    EXPECT_TRUE(t.needsDerivatives);
}

TEST(Codegen, UniformSubexpressionsAreHoistedOutOfVaryingRegions) {
    Program p = CompileOne(R"(
        surface s(float Kd = 1; float Ks = 2) {
            if (s > 0.5)
                Ci = Cs * (Kd * Ks + sin(Kd));
        })");
    // The uniform products and sin(Kd) are computed before the varying if.
    size_t ifAt = 0;
    for (size_t i = 0; i < p.code.size(); ++i)
        if (p.code[i].op == Opcode::if_) ifAt = i;
    ASSERT_GT(ifAt, 0u) << p.Disassemble();
    bool callBefore = false;
    for (size_t i = 0; i < ifAt; ++i) callBefore |= p.code[i].op == Opcode::call_;
    EXPECT_TRUE(callBefore) << p.Disassemble();
    // Inside the if only varying work remains.
    for (size_t i = ifAt + 1; p.code[i].op != Opcode::endif_; ++i) {
        bool anyVarying = false;
        ForEachRegister(p, p.code[i], [&](int r, bool) { anyVarying |= p.registers[size_t(r)].varying; });
        EXPECT_TRUE(anyVarying) << i << "\n" << p.Disassemble();
    }
}

TEST(Codegen, FunctionsAreInlinedWithOutputParametersByReference) {
    Program p = CompileOne(R"(
        void twice(output float x) { x *= 2; }
        float add(float a, b) { return a + b; }
        surface s() {
            float v = s;
            twice(v);
            Ci = add(v, t);
        })");
    EXPECT_EQ(Count(p, Opcode::fnbegin_), 0u);
    EXPECT_EQ(Count(p, Opcode::mul_), 1u);
    EXPECT_EQ(Count(p, Opcode::add_), 1u);
    // Instructions from the function keep the function's source line.
    for (const auto& ins : p.code)
        if (ins.op == Opcode::mul_) {
            EXPECT_EQ(ins.line, 2);
        }
}

TEST(Codegen, StructuredControlFlowLinks) {
    Program p = CompileOne(R"(
        surface s() {
            uniform float i;
            float acc = 0;
            for (i = 0; i < 10; i += 1) {
                if (s > i / 10) break;
                if (t > i / 10) continue;
                acc += 1;
            }
            illuminance (P, N, PI / 2) { acc += 1; }
            Ci = acc;
        })");
    for (size_t i = 0; i < p.code.size(); ++i) {
        const Instruction& ins = p.code[i];
        switch (ins.op) {
        case Opcode::break_: EXPECT_EQ(p.code[size_t(ins.match)].op, Opcode::endloop_); break;
        case Opcode::continue_: EXPECT_EQ(p.code[size_t(ins.match)].op, Opcode::loopnext_); break;
        case Opcode::loop_: EXPECT_EQ(p.code[size_t(ins.match)].op, Opcode::endloop_); break;
        case Opcode::illuminance_: EXPECT_EQ(p.code[size_t(ins.match)].op, Opcode::endilluminance_); break;
        default: break;
        }
    }
    EXPECT_FALSE(Named(p, "i")->varying);
    EXPECT_EQ(Count(p, Opcode::illuminance_), 1u);
}

TEST(Codegen, ParameterDefaults) {
    Program p = CompileOne(R"(
        surface s(float Ka = 1; color c = color "rgb" (1, 0, 0); float ang = radians(90);
                  vector up = vector "shader" (0, 0, 1); float arr[2] = {3, 4}; output varying float o = 0) {
            Ci = Ka * c * ang * arr[1] * o; N = up;
        })");
    ASSERT_EQ(p.parameters.size(), 6u);
    auto param = [&](int i) -> const Register& { return p.registers[size_t(p.parameters[size_t(i)].reg)]; };
    EXPECT_EQ(param(0).value.floats, std::vector<float>{1});
    EXPECT_EQ(param(1).value.floats, (std::vector<float>{1, 0, 0}));
    EXPECT_FLOAT_EQ(param(2).value.floats.at(0), float(M_PI / 2));
    // A default that needs a space transform runs at render time.
    EXPECT_GT(p.parameters[3].initEnd, p.parameters[3].initBegin);
    EXPECT_EQ(param(4).value.floats, (std::vector<float>{3, 4}));
    EXPECT_TRUE(param(5).output);
    EXPECT_TRUE(param(5).varying);
    EXPECT_FALSE(param(0).varying);
    EXPECT_EQ(p.FindParameter("ang"), 2);
}

TEST(Codegen, ParameterDefaultsFoldOrKeepTheirSourceText) {
    Program p = CompileOne(R"(
        surface s(float a = radians(30); float b = a * (2 + a); float arr[2] = {1, cos(0) * 3};
                  string n = concat("ab", "cd"); point q = point "world" (0, 0, 0);
                  string f = format("%d", 1); float neg = -(-a)) {
            Ci = a + b + arr[1] + xcomp(q) + neg; printf("%s %s", n, f);
        })");
    ASSERT_EQ(p.parameters.size(), 7u);
    auto param = [&](int i) -> const Register& { return p.registers[size_t(p.parameters[size_t(i)].reg)]; };
    auto runs = [&](int i) { return p.parameters[size_t(i)].initEnd > p.parameters[size_t(i)].initBegin; };
    // Folded: pi/6, an array of constants, a concatenation of literals.
    EXPECT_FALSE(runs(0));
    EXPECT_FLOAT_EQ(param(0).value.floats.at(0), float(M_PI / 6));
    EXPECT_FALSE(runs(2));
    EXPECT_EQ(param(2).value.floats, (std::vector<float>{1, 3}));
    EXPECT_FALSE(runs(3));
    EXPECT_EQ(param(3).value.strings, std::vector<std::string>{"abcd"});
    // Not folded (another parameter, a space, format): the source text is kept.
    EXPECT_TRUE(runs(1));
    EXPECT_EQ(p.parameters[1].source, "a * (2 + a)");
    EXPECT_TRUE(runs(4));
    EXPECT_EQ(p.parameters[4].source, "point \"world\" (0, 0, 0)");
    EXPECT_EQ(p.parameters[5].source, "format(\"%d\", 1)");
    EXPECT_EQ(p.parameters[6].source, "- -a");
    EXPECT_EQ(p.parameters[0].source, "radians(30)");
}

TEST(Codegen, UserFunctionsHideBuiltinsOfTheSameName) {
    // The chapter's own faceforward (section 7.5), written in SL.
    Program p = CompileOne(R"(
        vector faceforward(vector N, I, Nref) { return (I.Nref > 0) ? -N : N; }
        surface s() { Ci = color faceforward(vector N, I, vector Ng); })");
    for (const auto& b : p.builtins) EXPECT_NE(b.name, "faceforward");
    EXPECT_EQ(Count(p, Opcode::dot_), 1u);
    EXPECT_EQ(Count(p, Opcode::neg_), 1u);
}

TEST(Codegen, UniformParameterCheckCostsNothing) {
    // The argument check of a uniform function parameter leaves no code.
    auto compile = [](const char* storage) {
        return CompileOne(std::string("float twice(") + storage +
                          " float x) { return 2 * x; }\n"
                          "surface s(float k = 1) { uniform float u = twice(k); Ci = u * s; }");
    };
    Program plain = compile(""), uniform = compile("uniform");
    EXPECT_EQ(uniform.code.size(), plain.code.size());
    EXPECT_EQ(uniform.registers.size(), plain.registers.size());
}

TEST(Codegen, EveryInstructionKeepsItsSourceLine) {
    Program p = CompileOne("surface s()\n{\n  float a = s;\n  Ci = a * t;\n}\n");
    for (const auto& ins : p.code) {
        EXPECT_GE(ins.line, 3);
        EXPECT_LE(ins.line, 4);
    }
}

TEST(Codegen, LightShaders) {
    Program p = CompileOne(R"(
        light pl(float intensity = 1; color lightcolor = 1; point from = point "shader" (0, 0, 0)) {
            illuminate (from) Cl = intensity * lightcolor / (L . L);
        })");
    EXPECT_EQ(p.type, ShaderType::Light);
    EXPECT_EQ(Count(p, Opcode::illuminate_), 1u);
    EXPECT_TRUE(Contains(p.globalsWritten, "Cl"));
    EXPECT_TRUE(Contains(p.globalsWritten, "L"));
}

} // namespace

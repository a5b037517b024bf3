// The .slo format: round trip and rejection of malformed input.

#include "slvm/compiler/compiler.h"
#include "slvm/slo.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using namespace slvm;

bool SamePrograms(const Program& a, const Program& b) {
    if (a.type != b.type || a.name != b.name || a.files != b.files || a.bodyBegin != b.bodyBegin ||
        a.globalsRead != b.globalsRead || a.globalsWritten != b.globalsWritten ||
        a.needsDerivatives != b.needsDerivatives || !(a.builtins == b.builtins))
        return false;
    if (a.registers.size() != b.registers.size() || a.code.size() != b.code.size() ||
        a.parameters.size() != b.parameters.size())
        return false;
    for (size_t i = 0; i < a.registers.size(); ++i) {
        const auto &x = a.registers[i], &y = b.registers[i];
        if (x.name != y.name || !(x.type == y.type) || x.kind != y.kind || x.varying != y.varying ||
            x.output != y.output || !(x.value == y.value))
            return false;
    }
    for (size_t i = 0; i < a.code.size(); ++i) {
        const auto &x = a.code[i], &y = b.code[i];
        if (x.op != y.op || x.args != y.args || x.line != y.line || x.file != y.file || x.match != y.match)
            return false;
    }
    for (size_t i = 0; i < a.parameters.size(); ++i)
        if (a.parameters[i].reg != b.parameters[i].reg || a.parameters[i].initBegin != b.parameters[i].initBegin ||
            a.parameters[i].initEnd != b.parameters[i].initEnd || a.parameters[i].source != b.parameters[i].source)
            return false;
    return true;
}

const char* kShader = R"(
    float helper(float x; output color c) { c = color(x, 1 - x, 0.5); return x * x; }
    surface rt(float Kd = 0.8; string map = "tex \"q\".tx"; color tint = color "hsv" (0.1, 0.5, 1);
               float weights[3] = {0.25, 0.5, 1e-7}; output varying color aov = 0) {
        color c;
        float w = helper(s, c);
        uniform float i;
        for (i = 0; i < 3; i += 1) { if (t > weights[i]) break; w += weights[i]; }
        illuminance (P, N, PI / 2) { aov += Cl * w; }
        Ci = c * Kd * tint * color texture(map[1], s, t, "blur", 0.1) + aov;
        Oi = Os;
        printf("done %f\n", w);
    })";

TEST(Slo, RoundTripIsExact) {
    auto r = compiler::CompileSource(kShader, "rt.sl");
    ASSERT_TRUE(r.ok) << r.diagnostics.Format();
    const Program& p = r.programs.at(0);
    std::string text = WriteSlo(p);
    Program back;
    std::string err;
    ASSERT_TRUE(ReadSlo(text, back, &err)) << err << "\n" << text;
    EXPECT_TRUE(SamePrograms(p, back));
    EXPECT_EQ(WriteSlo(back), text);
}

TEST(Slo, DefaultSourceTextIsOptional) {
    auto r = compiler::CompileSource(kShader, "rt.sl");
    ASSERT_TRUE(r.ok) << r.diagnostics.Format();
    const Program& p = r.programs.at(0);
    ASSERT_EQ(p.parameters.size(), 5u);
    EXPECT_EQ(p.parameters[2].source, "color \"hsv\" (0.1, 0.5, 1)");
    EXPECT_EQ(p.parameters[1].source, "\"tex \\\"q\\\".tx\"");
    // A file written before parameter lines carried the source text reads
    // the same, with empty texts.
    std::string text = WriteSlo(p);
    size_t begin = text.find("parameters "), end = text.find("body ");
    ASSERT_NE(begin, std::string::npos);
    std::string params = text.substr(begin, end - begin), old;
    for (size_t i = 0; i < params.size(); ++i) {
        if (params[i] != '"') {
            old += params[i];
            continue;
        }
        for (++i; i < params.size() && params[i] != '"'; ++i)
            if (params[i] == '\\') ++i;
    }
    text = text.substr(0, begin) + old + text.substr(end);
    Program back;
    std::string err;
    ASSERT_TRUE(ReadSlo(text, back, &err)) << err << "\n" << text;
    ASSERT_EQ(back.parameters.size(), p.parameters.size());
    for (size_t i = 0; i < back.parameters.size(); ++i) {
        EXPECT_TRUE(back.parameters[i].source.empty());
        EXPECT_EQ(back.parameters[i].initEnd, p.parameters[i].initEnd);
    }
}

TEST(Slo, FileRoundTrip) {
    auto r = compiler::CompileSource(kShader, "rt.sl");
    ASSERT_TRUE(r.ok);
    auto path = (std::filesystem::temp_directory_path() / "slo_test_rt.slo").string();
    std::string err;
    ASSERT_TRUE(SaveSlo(r.programs[0], path, &err)) << err;
    Program back;
    ASSERT_TRUE(LoadSlo(path, back, &err)) << err;
    EXPECT_TRUE(SamePrograms(r.programs[0], back));
    std::filesystem::remove(path);
}

TEST(Slo, RejectsMalformedInput) {
    auto r = compiler::CompileSource(kShader, "rt.sl");
    ASSERT_TRUE(r.ok);
    std::string good = WriteSlo(r.programs[0]);
    Program p;
    std::string err;
    EXPECT_FALSE(ReadSlo("", p, &err));
    EXPECT_FALSE(ReadSlo("SLO 999\n", p, &err));
    EXPECT_NE(err.find("version"), std::string::npos);
    // Truncations at many points must all fail cleanly.
    for (size_t cut = 0; cut < good.size(); cut += 37) EXPECT_FALSE(ReadSlo(good.substr(0, cut), p)) << cut;
    // A register index out of range is caught by verification.
    std::string bad = good;
    size_t at = bad.find("  mov ");
    ASSERT_NE(at, std::string::npos);
    size_t eol = bad.find('\n', at);
    bad.replace(at, eol - at, "  mov 0:1:1 2 0 99999");
    EXPECT_FALSE(ReadSlo(bad, p, &err));
    EXPECT_NE(err.find("invalid program"), std::string::npos) << err;
    // Broken nesting is caught too.
    std::string unbalanced = good;
    size_t e = unbalanced.find("  endloop ");
    ASSERT_NE(e, std::string::npos);
    unbalanced.replace(e, 9, "  nop    ");
    EXPECT_FALSE(ReadSlo(unbalanced, p, &err));
}

TEST(Slo, VerifyChecksOperandTypes) {
    Program p;
    p.registers.resize(3);
    p.registers[0].type = Type(BaseType::Float);
    p.registers[1].type = Type(BaseType::Color);
    p.registers[2].type = Type(BaseType::Bool);
    Instruction add;
    add.op = Opcode::add_;
    add.args = {0, 0, 1}; // float = float + color: the compiler would have promoted
    p.code = {add};
    std::string err;
    EXPECT_FALSE(p.Verify(&err));
    EXPECT_NE(err.find("operand types"), std::string::npos) << err;
    p.code[0].args = {0, 0, 0};
    EXPECT_TRUE(p.Verify(&err)) << err;
    Instruction cond;
    cond.op = Opcode::if_;
    cond.args = {0}; // a float is not a condition
    p.code = {cond};
    EXPECT_FALSE(p.Verify(&err));
}

TEST(Slo, OpcodeTableIsGeneratedFromTheDefFile) {
    Opcode op;
    ASSERT_TRUE(OpcodeFromName("illuminance", op));
    EXPECT_EQ(op, Opcode::illuminance_);
    EXPECT_EQ(GetOpcodeInfo(Opcode::add_).operands, "dss");
    EXPECT_FALSE(GetOpcodeInfo(Opcode::call_).meaning.empty());
    EXPECT_FALSE(OpcodeFromName("nosuchop", op));
}

} // namespace

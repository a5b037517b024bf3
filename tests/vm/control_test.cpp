// Varying control flow: the SIMD path against the scalar reference path
// (one point at a time), uniform work counted once per grid, profiles.

#include "vm_test_util.h"

#include <algorithm>
#include <cstring>
#include <random>

namespace slvm::vm::test {
namespace {

// Runs src on a w x h grid, SIMD or scalar; returns Ci and Oi per point.
std::vector<float> RunCi(const std::shared_ptr<const Shader>& sh, int w, int h, bool scalar, Profile* prof = nullptr,
                         std::string* printed = nullptr) {
    DefaultRendererServices svc;
    svc.capture = true;
    ShadingGrid g(svc);
    SetupGrid(g, w, h);
    g.options.scalarReference = scalar;
    g.options.profile = prof;
    ShaderInstance inst(sh);
    std::string error;
    EXPECT_TRUE(g.Run(inst, &error)) << error;
    std::vector<float> out;
    for (const char* name : {"Ci", "Oi"})
        for (int i = 0; i < g.Size(); ++i)
            for (int c = 0; c < 3; ++c) out.push_back(G(g, name, i, c));
    if (printed) *printed = svc.printed;
    return out;
}

void ExpectSameBits(const std::string& src, int w = 7, int h = 5) {
    auto sh = Compile(src);
    ASSERT_TRUE(sh);
    std::vector<float> a = RunCi(sh, w, h, false), b = RunCi(sh, w, h, true);
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k)
        ASSERT_EQ(std::memcmp(&a[k], &b[k], sizeof(float)), 0)
            << "value " << k << ": simd " << a[k] << " scalar " << b[k] << "\n" << src;
}

TEST(Control, NestedLoopsWithBreakAndContinueMatchScalar) {
    ExpectSameBits(R"(
surface t() {
  float acc = 0, acc2 = 0;
  float i, j, k;
  for (i = 0; i < u * 6; i += 1) {
    for (j = 0; j < v * 5 + 1; j += 1) {
      if (j > i) continue 2;
      if (i + j > 6) break 2;
      for (k = 0; k < 4; k += 1) {
        if (k * u > 1.5) break;
        if (k == 1 && v > .4) continue;
        if (k == 2 && u > .7) continue 3;
        acc += k + j * 10;
      }
      acc2 += 1;
    }
    acc2 += i * 100;
  }
  Ci = color(acc, acc2, i + j + k);
  Oi = color(i, j, k);
}
)");
}

// printf under nested varying loops with partial break/continue prints
// the same lines, in the same order, as the point-by-point reference.
TEST(Control, PrintfInVaryingLoopsMatchesScalar) {
    auto sh = Compile(R"(
surface t() {
  float i, j;
  printf("grid\n");
  for (i = 0; i < 3; i += 1) {
    for (j = 0; j < 3; j += 1) {
      if (j > u * 3) continue 2;
      if (i + j > v * 4 + 1) break 2;
      if (j == 1) printf("%g %g %g\n", i, j, u + v);
    }
  }
  Ci = i;
}
)");
    ASSERT_TRUE(sh);
    std::string simd, scalar;
    RunCi(sh, 4, 3, false, nullptr, &simd);
    RunCi(sh, 4, 3, true, nullptr, &scalar);
    EXPECT_FALSE(simd.empty());
    // The SIMD path prints per instruction, point order within it; the
    // scalar path point by point. Same lines, grouped differently: compare
    // the multisets, and the uniform line once per grid vs once per point.
    auto lines = [](const std::string& t) {
        std::vector<std::string> v;
        size_t a = 0;
        while (a < t.size()) {
            size_t b = t.find('\n', a);
            v.push_back(t.substr(a, b - a));
            a = b + 1;
        }
        return v;
    };
    std::vector<std::string> a = lines(simd), b = lines(scalar);
    EXPECT_EQ(std::count(a.begin(), a.end(), "grid"), 1);
    EXPECT_EQ(std::count(b.begin(), b.end(), "grid"), 12); // every one-point grid prints it
    a.erase(std::remove(a.begin(), a.end(), "grid"), a.end());
    b.erase(std::remove(b.begin(), b.end(), "grid"), b.end());
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b);
}

TEST(Control, WhileLoopsTernaryAndEarlyReturn) {
    ExpectSameBits(R"(
float f(float x) {
  float y = x;
  while (y < 1) { y += .3; if (y > .8) break; }
  return x > .5 ? x * 2 : -y;
}
void g(float x; output float a) {
  a = 0;
  while (a < 5) {
    a += 1;
    if (x * a > 2) {
      a = a * 10;
      return;
    }
  }
  a = -a;
}
surface t() {
  float n = 0, x = u;
  while (x < 3) { x += v + .25; n += 1; if (n > 6) break; }
  float q = u > v ? f(u) : f(v) + 1;
  float w = 0, a = 0, b = 0;
  g(u, a);
  g(v * 3, b);
  Ci = color(n, q, w);
  Oi = color(x, a, b);
}
)");
}

// A small random program generator: nested loops with varying bounds,
// conditions, break N and continue N.
struct Gen {
    std::mt19937 rng;
    int loops = 0; // enclosing loops
    int counter = 0;
    std::string out;
    explicit Gen(unsigned seed) : rng(seed) {}
    int R(int n) { return int(rng() % unsigned(n)); }
    std::string Val() {
        static const char* const vals[] = {"u", "v", "acc", "u * v", "(u + v)", "1", "2.5"};
        std::string s = vals[R(7)];
        if (loops > 0 && R(2)) s = "i" + std::to_string(R(loops));
        return s;
    }
    std::string Cond() {
        static const char* const ops[] = {"<", ">", "<=", ">=", "=="};
        return Val() + " " + ops[R(5)] + " " + std::to_string(R(20) / 10.0);
    }
    void Stmt(int depth) {
        int kind = depth > 3 ? 0 : R(loops > 0 ? 6 : 4);
        switch (kind) {
        case 0:
        case 1: out += "acc += " + Val() + " * " + std::to_string(R(5) + 1) + ";\n"; break;
        case 2:
            out += "if (" + Cond() + ") {\n";
            Block(depth + 1);
            if (R(2)) {
                out += "} else {\n";
                Block(depth + 1);
            }
            out += "}\n";
            break;
        case 3: {
            std::string c = "i" + std::to_string(loops);
            static const char* const bounds[] = {"u * 5", "v * 4 + 1", "3", "u * v * 6"};
            out += "for (" + c + " = 0; " + c + " < " + bounds[R(4)] + "; " + c + " += 1) {\n";
            ++loops;
            Block(depth + 1);
            --loops;
            out += "}\n";
            break;
        }
        default: {
            int n = R(loops) + 1;
            out += "if (" + Cond() + ") " + (R(2) ? "break " : "continue ") + std::to_string(n) + ";\n";
            break;
        }
        }
    }
    void Block(int depth) {
        int k = R(3) + 1;
        for (int s = 0; s < k; ++s) Stmt(depth);
    }
    std::string Program() {
        out = "surface t() {\nfloat acc = 0;\nfloat i0 = 0, i1 = 0, i2 = 0, i3 = 0, i4 = 0;\n";
        Block(0);
        out += "Ci = color(acc, i0 + i1 * 10, i2 + i3 * 10);\nOi = color(i4, 0, 0);\n}\n";
        return out;
    }
};

TEST(Control, RandomProgramsMatchScalar) {
    int compiled = 0;
    for (unsigned seed = 1; seed <= 60; ++seed) {
        Gen g(seed);
        std::string src = g.Program();
        compiler::CompileResult r = compiler::CompileSource(src, "random.sl");
        if (!r.ok) continue; // e.g. a loop depth the generator got wrong
        ++compiled;
        ExpectSameBits(src, 6, 4);
    }
    EXPECT_GT(compiled, 40);
}

TEST(Control, UniformWorkRunsOncePerGrid) {
    auto sh = Compile(R"(
surface t(float K = 3;) {
  uniform float k = 0;
  uniform float j;
  for (j = 0; j < 10; j += 1) {
    k += j * K;
  }
  Ci = color(k) + color(u);
}
)");
    ASSERT_TRUE(sh);
    Profile prof;
    std::vector<float> ci = RunCi(sh, 16, 16, false, &prof);
    EXPECT_FLOAT_EQ(ci[0], 135);
    ASSERT_EQ(prof.shaders.size(), 1u);
    const ShaderProfile& sp = prof.shaders[0];
    uint64_t loopLineUniform = 0, line8Varying = 0;
    for (size_t pc = 0; pc < sp.instructions.size(); ++pc) {
        const Instruction& ins = sp.program->code[pc];
        const InstructionCounters& c = sp.instructions[pc];
        if (ins.line >= 3 && ins.line <= 7) {
            // Each instruction of the uniform loop runs at most 11 times for
            // the 256-point grid, always as a uniform execution.
            EXPECT_LE(c.executions, 11u) << pc;
            if (ins.op != Opcode::loop_ && ins.op != Opcode::endloop_ && ins.op != Opcode::loopnext_) {
                EXPECT_EQ(c.varyingExecutions, 0u) << pc;
            }
            loopLineUniform += c.uniformExecutions;
        }
        if (ins.line == 8) line8Varying += c.varyingExecutions;
    }
    EXPECT_GE(loopLineUniform, 30u);
    EXPECT_GT(line8Varying, 0u);
    // The per-line view and JSON see the same counters.
    // Every instruction of the body line ran once per iteration (10 times).
    uint64_t bodyInstructions = 0;
    for (size_t pc = 0; pc < sp.instructions.size(); ++pc)
        if (sp.program->code[pc].line == 6) {
            EXPECT_EQ(sp.instructions[pc].executions, 10u);
            ++bodyInstructions;
        }
    bool found = false;
    for (auto& [line, c] : sp.ByLine()) found |= line.line == 6 && c.executions == 10 * bodyInstructions;
    EXPECT_TRUE(found);
    EXPECT_NE(prof.ToJson().find("\"lines\""), std::string::npos);
    EXPECT_NE(prof.ToText().find("shader t"), std::string::npos);
}

TEST(Control, ActivePointCountsShowMaskedWork) {
    auto sh = Compile("surface t() { float x = 0; if (u > .5) { x = u * 3; } Ci = x; }");
    ASSERT_TRUE(sh);
    Profile prof;
    RunCi(sh, 4, 1, false, &prof);
    const ShaderProfile& sp = prof.shaders[0];
    bool sawMasked = false;
    for (size_t pc = 0; pc < sp.instructions.size(); ++pc)
        if (sp.program->code[pc].op == Opcode::mul_ && sp.instructions[pc].executions) {
            EXPECT_EQ(sp.instructions[pc].activePoints, 2u);
            EXPECT_EQ(sp.instructions[pc].gridPoints, 4u);
            sawMasked = true;
        }
    EXPECT_TRUE(sawMasked);
}

TEST(Control, AllFalseBranchIsSkipped) {
    auto sh = Compile("surface t() { float x = 1; if (u > 2) { x = sin(u); } else { x = 2; } Ci = x; }");
    ASSERT_TRUE(sh);
    Profile prof;
    std::vector<float> ci = RunCi(sh, 4, 4, false, &prof);
    EXPECT_EQ(ci[0], 2);
    const ShaderProfile& sp = prof.shaders[0];
    for (size_t pc = 0; pc < sp.instructions.size(); ++pc)
        if (sp.program->code[pc].op == Opcode::call_) {
            EXPECT_EQ(sp.instructions[pc].executions, 0u);
        }
}

TEST(Control, ParametersDefaultsAndOverrides) {
    auto sh = Compile(R"(
surface t(float a = 2; float b = a * 3; color c = color(1, 2, 3); varying float d = 0; string s = "x";
          output varying float o = 0;) {
  o = a + b + comp(c, 2) + d + match("^y$", s) * 1000;
  Ci = o;
}
)");
    ASSERT_TRUE(sh);
    DefaultRendererServices svc;
    ShadingGrid g(svc);
    SetupGrid(g, 2, 1);
    ShaderInstance inst(sh);
    ASSERT_TRUE(g.Run(inst));
    EXPECT_EQ(g.Parameter(inst, "o").At(0), 2 + 6 + 3);
    inst.Set("a", {5});
    inst.Set("c", {7}); // one float fills a colour
    inst.Set("d", {10, 20}); // per point
    inst.SetString("s", {"y"});
    SetupGrid(g, 2, 1);
    ASSERT_TRUE(g.Run(inst));
    EXPECT_EQ(g.Parameter(inst, "o").At(0), 5 + 15 + 7 + 10 + 1000);
    EXPECT_EQ(g.Parameter(inst, "o").At(1), 5 + 15 + 7 + 20 + 1000);
    EXPECT_EQ(G(g, "Ci", 1, 2), 5 + 15 + 7 + 20 + 1000);
}

TEST(Control, UnimplementedOrBrokenProgramsAreRejected) {
    Program p;
    p.name = "bad";
    p.builtins.push_back({"nosuch", "f", "f", ""});
    std::string error;
    EXPECT_FALSE(Shader::Create(p, &error));
    EXPECT_FALSE(error.empty());
}

} // namespace
} // namespace slvm::vm::test

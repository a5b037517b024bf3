// Compiles every shader of tests/slvm/valid, tests/slvm/invalid and shaders/
// and checks the "// expect-error:" / "// expect-warning:" annotations.

#include "slvm/compiler/compiler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using slvm::compiler::Severity;

struct Expectation {
    Severity severity;
    int line;
    std::string substring;
};

std::string Lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

std::vector<Expectation> ReadExpectations(const std::string& path) {
    std::ifstream f(path);
    std::string line;
    std::vector<Expectation> out;
    static const std::regex re(R"(//\s*expect-(error|warning):\s*(\d+):\s*(.*?)\s*$)");
    while (std::getline(f, line)) {
        std::smatch m;
        if (std::regex_search(line, m, re))
            out.push_back({m[1] == "error" ? Severity::Error : Severity::Warning, std::stoi(m[2]), Lower(m[3])});
    }
    return out;
}

std::vector<std::string> ShadersIn(const std::string& dir) {
    std::vector<std::string> files;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".sl") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

struct SuiteCase {
    std::string path;
    bool mustFail;
};

std::vector<SuiteCase> AllCases() {
    std::vector<SuiteCase> cases;
    for (const auto& f : ShadersIn(std::string(SLVM_TEST_DIR) + "/valid")) cases.push_back({f, false});
    for (const auto& f : ShadersIn(std::string(SLVM_TEST_DIR) + "/invalid")) cases.push_back({f, true});
    for (const auto& f : ShadersIn(SLVM_SHADER_DIR)) cases.push_back({f, false});
    return cases;
}

/// Prints a case as its path in test output.
[[maybe_unused]] void PrintTo(const SuiteCase& c, std::ostream* os) { *os << c.path; }

class SuiteTest : public ::testing::TestWithParam<SuiteCase> {};

TEST_P(SuiteTest, MatchesAnnotations) {
    const SuiteCase& c = GetParam();
    auto result = slvm::compiler::CompileFile(c.path);
    std::string report = result.diagnostics.Format();
    auto expected = ReadExpectations(c.path);
    auto diags = result.diagnostics.Sorted();
    std::string fileName = c.path;
    auto inFile = [&](const slvm::compiler::Diagnostic& d) {
        return result.diagnostics.FileName(d.loc.file) == fileName;
    };
    for (const Expectation& e : expected) {
        bool found = std::any_of(diags.begin(), diags.end(), [&](const auto& d) {
            return d.severity == e.severity && d.loc.line == e.line && inFile(d) &&
                   Lower(d.message).find(e.substring) != std::string::npos;
        });
        EXPECT_TRUE(found) << "missing " << (e.severity == Severity::Error ? "error" : "warning") << " on line "
                           << e.line << " containing '" << e.substring << "'\ncompiler said:\n"
                           << report;
    }
    for (const auto& d : diags) {
        // Messages name what the user wrote, never a nameless compiler temporary.
        EXPECT_EQ(d.message.find("''"), std::string::npos) << "message names nothing: " << result.diagnostics.Format(d);
        if (d.severity != Severity::Error) continue;
        bool annotated = std::any_of(expected.begin(), expected.end(), [&](const Expectation& e) {
            return e.severity == Severity::Error && e.line == d.loc.line && inFile(d);
        });
        EXPECT_TRUE(annotated) << "unexpected error: " << result.diagnostics.Format(d);
    }
    if (c.mustFail) {
        EXPECT_FALSE(result.ok) << "expected the compilation to fail";
        EXPECT_TRUE(std::any_of(expected.begin(), expected.end(),
                                [](const Expectation& e) { return e.severity == Severity::Error; }))
            << "invalid-suite file without an expect-error annotation";
    } else {
        EXPECT_TRUE(result.ok) << report;
        EXPECT_FALSE(result.programs.empty());
        for (auto p : result.programs) {
            std::string err;
            EXPECT_TRUE(p.Verify(&err)) << err;
        }
    }
}

std::string CaseName(const ::testing::TestParamInfo<SuiteCase>& info) {
    fs::path p(info.param.path);
    std::string dir = p.parent_path().filename().string();
    std::string name = dir + "_" + p.stem().string();
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Shaders, SuiteTest, ::testing::ValuesIn(AllCases()), CaseName);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(SuiteTest);

} // namespace

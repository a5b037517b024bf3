// The shader-profile report and terminal summary on a hand-built profile:
// every figure expected here is computed by hand from the counts put in.

#include "slvm/vm/profile_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace slvm::vm {
namespace {

namespace fs = std::filesystem;

InstructionCounters Counts(uint64_t executions, uint64_t uniform, uint64_t activePoints, uint64_t gridPoints,
                           uint64_t nanoseconds) {
    InstructionCounters c;
    c.executions = executions;
    c.uniformExecutions = uniform;
    c.varyingExecutions = executions - uniform;
    c.activePoints = activePoints;
    c.gridPoints = gridPoints;
    c.nanoseconds = nanoseconds;
    return c;
}

void AddInstruction(ShaderProfile& s, int file, int line, const char* op, const std::string& callee,
                    const InstructionCounters& c) {
    s.instructions.push_back(c);
    s.lines.push_back(line);
    s.fileOf.push_back(file);
    s.ops.push_back(op);
    s.callee.push_back(callee);
    s.match.push_back(-1);
}

// Two shaders, in the profile's (name) order alpha, beta; beta takes more time.
//   alpha.sl:2  1.0 ms   4 executions (1 uniform), 150 of 301 points active
//   alpha.sl:3  0.4 ms   3 executions, 150 of 300
//   missing.h:7 0.6 ms   2 executions, 200 of 200 (a header that is not on disk)
//   beta.sl:2   6.0 ms  10 executions, 1000 of 1000
// Shading time 8.0 ms: beta 75%, alpha 25%; alpha.sl:2 is 12.5%.
class ProfileReportTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::path(::testing::TempDir()) / ("profile_report_test." + std::to_string(getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
        alphaFile = (dir / "alpha.sl").string();
        betaFile = (dir / "beta.sl").string();
        missingFile = (dir / "missing.h").string();
        std::ofstream(alphaFile) << "surface alpha() {\n  if (u < 0.5) {\n    Ci = 1;\n  }\n}\n";
        std::ofstream(betaFile) << "surface beta() {\n  Ci = noise(P);\n}\n";

        ShaderProfile& alpha = profile.shaders.emplace_back();
        alpha.name = "alpha";
        alpha.file = alphaFile;
        alpha.files = {alphaFile, missingFile};
        alpha.runs = 3;
        alpha.points = 300;
        AddInstruction(alpha, 0, 2, "lt", "", Counts(4, 1, 150, 301, 1000000));
        AddInstruction(alpha, 0, 3, "mov", "", Counts(3, 0, 150, 300, 400000));
        AddInstruction(alpha, 1, 7, "call", "noise", Counts(2, 0, 200, 200, 600000));

        ShaderProfile& beta = profile.shaders.emplace_back();
        beta.name = "beta";
        beta.file = betaFile;
        beta.files = {betaFile};
        beta.runs = 10;
        beta.points = 1000;
        AddInstruction(beta, 0, 2, "call", "noise", Counts(10, 0, 1000, 1000, 6000000));
    }
    void TearDown() override { fs::remove_all(dir); }

    fs::path dir;
    std::string alphaFile, betaFile, missingFile;
    Profile profile;
};

// The text from the element that opens with `open` to the next `close`.
std::string Element(const std::string& html, const std::string& open, const std::string& close) {
    size_t at = html.find(open);
    if (at == std::string::npos) return "";
    size_t end = html.find(close, at);
    return html.substr(at, end == std::string::npos ? std::string::npos : end + close.size() - at);
}

TEST_F(ProfileReportTest, SourceIsEscaped) {
    std::string html = ProfileReportHtml(profile);
    EXPECT_NE(html.find("if (u &lt; 0.5) {"), std::string::npos);
    EXPECT_EQ(html.find("u < 0.5"), std::string::npos);
}

TEST_F(ProfileReportTest, ShadersAreSortedByTime) {
    std::string html = ProfileReportHtml(profile);
    size_t beta = html.find("<h2>1. beta");
    size_t alpha = html.find("<h2>2. alpha");
    ASSERT_NE(beta, std::string::npos);
    ASSERT_NE(alpha, std::string::npos);
    EXPECT_LT(beta, alpha);
}

TEST_F(ProfileReportTest, HottestLinesComeFirst) {
    std::string table = Element(ProfileReportHtml(profile), "<table class=\"lines\" id=\"hottest\">", "</table>");
    size_t b2 = table.find(betaFile + ":2<"), a2 = table.find(alphaFile + ":2<");
    size_t m7 = table.find(missingFile + ":7<"), a3 = table.find(alphaFile + ":3<");
    ASSERT_NE(b2, std::string::npos);
    ASSERT_NE(a2, std::string::npos);
    ASSERT_NE(m7, std::string::npos);
    ASSERT_NE(a3, std::string::npos);
    EXPECT_LT(b2, a2);
    EXPECT_LT(a2, m7);
    EXPECT_LT(m7, a3);
    // The source text of the line stands beside it.
    EXPECT_NE(table.find("Ci = noise(P);"), std::string::npos);
}

TEST_F(ProfileReportTest, SharesOfTheShadersSumToTheWhole) {
    std::string html = ProfileReportHtml(profile);
    // Each shader's summary row: time, then share of shading.
    std::string beta = Element(Element(html, "<h2>1. beta", "</table>"), "<tr><td>", "</tr>");
    std::string alpha = Element(Element(html, "<h2>2. alpha", "</table>"), "<tr><td>", "</tr>");
    // beta 6 of 8 ms; alpha 1 + 0.4 + 0.6 = 2 of 8 ms; 10 grids, 1000 points; 3 grids, 300 points.
    EXPECT_EQ(beta, "<tr><td>6.000 ms</td><td>75.0%</td><td>10</td><td>1000</td><td>0.0%</td><td>100.0%</td></tr>");
    // alpha: 1 uniform of 9 executions = 11.1%; 500 of 801 points active = 62.4%.
    EXPECT_EQ(alpha, "<tr><td>2.000 ms</td><td>25.0%</td><td>3</td><td>300</td><td>11.1%</td><td>62.4%</td></tr>");
    EXPECT_NE(html.find("8.000 ms of shading"), std::string::npos);
}

TEST_F(ProfileReportTest, LineShowsItsCounts) {
    std::string html = ProfileReportHtml(profile);
    // alpha is the second section (s1), its main file f0, line 2.
    std::string row = Element(html, "<tr id=\"s1-f0-l2\"", "</tr>");
    ASSERT_FALSE(row.empty());
    // 1 ms, 12.5% of 8 ms, 4 executions (1 uniform, 3 varying), 150/301 = 49.8% active,
    // 150/4 = 37.5 points per execution, bar 1/6 of the hottest line (beta's 6 ms).
    EXPECT_NE(row.find("<td>1.000 ms</td><td>12.5%</td><td>4</td><td>1</td><td>3</td><td>49.8%</td><td>37.5</td>"),
              std::string::npos)
        << row;
    EXPECT_NE(row.find("width:16.7%"), std::string::npos) << row;
    // A line that never ran is still shown, with its source only.
    std::string cold = Element(html, "<tr id=\"s1-f0-l1\"", "</tr>");
    EXPECT_NE(cold.find("surface alpha() {"), std::string::npos) << cold;
    EXPECT_EQ(cold.find(" ms"), std::string::npos) << cold;
}

TEST_F(ProfileReportTest, MissingSourceIsSaidAndItsLinesListed) {
    std::string html = ProfileReportHtml(profile);
    std::string block = Element(html, "<h4>" + missingFile, "</table>");
    ASSERT_FALSE(block.empty());
    EXPECT_NE(block.find("source not available"), std::string::npos);
    // Its counted line: 0.6 ms = 7.5% of 8 ms, 2 executions, 100 points each.
    std::string row = Element(block, "<tr id=\"s1-f1-l7\"", "</tr>");
    EXPECT_NE(row.find("<td>0.600 ms</td><td>7.5%</td><td>2</td><td>0</td><td>2</td><td>100.0%</td><td>100.0</td>"),
              std::string::npos)
        << row;
    // The files on disk are not said to be missing.
    EXPECT_EQ(Element(html, "<h4>" + alphaFile, "</table>").find("source not available"), std::string::npos);
}

TEST_F(ProfileReportTest, PlotsAreInlineSvgWithoutScriptOrNetwork) {
    std::string html = ProfileReportHtml(profile);
    EXPECT_NE(html.find("<svg"), std::string::npos);
    EXPECT_EQ(html.find("<script"), std::string::npos);
    EXPECT_EQ(html.find("<link"), std::string::npos);
    EXPECT_EQ(html.find("src="), std::string::npos);
    // Instruction kinds: "call noise" (0.6 + 6 ms), "lt" (1 ms), "mov" (0.4 ms).
    std::string kinds = Element(html, "aria-label=\"time per instruction kind\"", "</svg>");
    size_t noise = kinds.find(">call noise<"), lt = kinds.find(">lt<"), mov = kinds.find(">mov<");
    ASSERT_NE(noise, std::string::npos);
    ASSERT_NE(lt, std::string::npos);
    ASSERT_NE(mov, std::string::npos);
    EXPECT_LT(noise, lt);
    EXPECT_LT(lt, mov);
    EXPECT_NE(kinds.find("6.600 ms (82.5%)"), std::string::npos);
    // No hints today for this profile: the list says so for each shader.
    EXPECT_NE(html.find("no hints"), std::string::npos);
}

TEST_F(ProfileReportTest, SummaryListsEachShadersHottestLines) {
    std::string text = ProfileSummary(profile);
    size_t beta = text.find("  beta ("), alpha = text.find("  alpha (");
    ASSERT_NE(beta, std::string::npos) << text;
    ASSERT_NE(alpha, std::string::npos) << text;
    EXPECT_LT(beta, alpha);
    EXPECT_NE(text.find("2 shaders, 8.000 ms of shading"), std::string::npos) << text;
    EXPECT_NE(text.find("6.000 ms, 75.0%, 10 grids, 1000 points"), std::string::npos) << text;
    // alpha's lines, the most time first: line 2 (1/4 uniform, 150/301 active), the header's line 7, line 3.
    size_t l2 = text.find("line 2 ", alpha), m7 = text.find(missingFile + ":7", alpha), l3 = text.find("line 3 ", alpha);
    ASSERT_NE(l2, std::string::npos) << text;
    ASSERT_NE(m7, std::string::npos) << text;
    ASSERT_NE(l3, std::string::npos) << text;
    EXPECT_LT(l2, m7);
    EXPECT_LT(m7, l3);
    std::string line2 = text.substr(l2, text.find('\n', l2) - l2);
    EXPECT_NE(line2.find("1.000 ms  12.5%  uniform  25.0%  SIMD  49.8%  if (u < 0.5) {"), std::string::npos) << line2;
    // One line per shader when asked.
    std::string one = ProfileSummary(profile, 1);
    EXPECT_NE(one.find("line 2 "), std::string::npos) << one;
    EXPECT_EQ(one.find("line 3 "), std::string::npos) << one;
    EXPECT_EQ(one.find(missingFile), std::string::npos) << one;
}

// Hints (from a finder standing in for FindHints): each with its kind's
// title, a link to its line, its text and saving; the line marked in the source.
TEST_F(ProfileReportTest, HintsAreListedAndTheirLinesMarked) {
    auto finder = [](const ShaderProfile& s) {
        std::vector<ProfileHint> hints;
        if (s.name != "alpha") return hints;
        ProfileHint& a = hints.emplace_back();
        a.kind = HintKind::loop_invariant;
        a.where = {0, 2};
        a.subject = "u < 0.5";
        a.text = "move <it> out";
        a.savedNanoseconds = 250000;
        ProfileHint& b = hints.emplace_back();
        b.kind = HintKind::sparse_if;
        b.where = {1, 7};
        b.text = "sparse";
        b.savedNanoseconds = 1500000;
        return hints;
    };
    std::string html = ProfileReportHtml(profile, finder);
    std::string alpha = Element(html, "<h2>2. alpha", "</section>");
    std::string list = Element(alpha, "<ul class=\"hints\">", "</ul>");
    EXPECT_NE(list.find("<b>loop-invariant</b> at <a href=\"#s1-f0-l2\">" + alphaFile + ":2</a> (<code>u &lt; 0.5</code>): "
                        "move &lt;it&gt; out <i>saves about 0.250 ms</i>"),
              std::string::npos)
        << list;
    EXPECT_NE(list.find("<b>sparse varying if</b> at <a href=\"#s1-f1-l7\">" + missingFile + ":7</a>: sparse "
                        "<i>saves about 1.500 ms</i>"),
              std::string::npos)
        << list;
    std::string row = Element(html, "<tr id=\"s1-f0-l2\"", "</tr>");
    EXPECT_NE(row.find("class=\"ran hinted\""), std::string::npos) << row;
    EXPECT_NE(row.find("title=\"loop-invariant: move &lt;it&gt; out\""), std::string::npos) << row;
    EXPECT_EQ(Element(html, "<tr id=\"s1-f0-l3\"", "</tr>").find("hinted"), std::string::npos);
    // beta has none.
    EXPECT_NE(Element(html, "<h2>1. beta", "</section>").find("no hints"), std::string::npos);
    EXPECT_EQ(alpha.find("no hints"), std::string::npos);
}

// A header recorded by its #include name is read beside the shader; the main
// file under a second name (a symbolic link the preprocessor resolved) is
// one block with the first.
TEST_F(ProfileReportTest, HeadersBesideTheShaderAndOneFileUnderTwoNames) {
    std::string gamma = (dir / "gamma.sl").string(), link = (dir / "link.sl").string();
    std::ofstream(gamma) << "surface gamma() {\n  Ci = fancy(u);\n}\n";
    std::ofstream(dir / "gamma_inc.h") << "float fancy(float x) { return x * x; }\n";
    fs::create_symlink(gamma, link);
    Profile p;
    ShaderProfile& s = p.shaders.emplace_back();
    s.name = "gamma";
    s.file = gamma;
    s.files = {gamma, "gamma_inc.h", link};
    AddInstruction(s, 2, 2, "mov", "", Counts(1, 0, 16, 16, 3000));
    AddInstruction(s, 1, 1, "mul", "", Counts(1, 0, 16, 16, 1000));
    std::string html = ProfileReportHtml(p);
    // Line 2 of the link shows as line 2 of gamma.sl: 3 of 4 us = 75%.
    std::string row = Element(html, "<tr id=\"s0-f0-l2\"", "</tr>");
    EXPECT_NE(row.find("<td>0.003 ms</td><td>75.0%</td><td>1</td>"), std::string::npos) << row;
    EXPECT_NE(row.find("Ci = fancy(u);"), std::string::npos) << row;
    EXPECT_EQ(html.find("<h4>" + link), std::string::npos);
    std::string header = Element(html, "<h4>gamma_inc.h", "</table>");
    EXPECT_EQ(header.find("source not available"), std::string::npos) << header;
    EXPECT_NE(header.find("return x * x;"), std::string::npos) << header;
    EXPECT_NE(Element(html, "<tr id=\"s0-f1-l1\"", "</tr>").find("<td>0.001 ms</td><td>25.0%</td>"),
              std::string::npos);
}

TEST_F(ProfileReportTest, WriteCreatesTheDirectoryAndLeavesNoTemporary) {
    fs::path out = dir / "a" / "b";
    std::string error;
    ASSERT_TRUE(WriteProfileReport(profile, out.string(), &error)) << error;
    std::ifstream in(out / "index.html");
    std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(html, ProfileReportHtml(profile));
    EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
    // A file where the directory should be is an error, with nothing written.
    std::ofstream(dir / "file") << "x";
    EXPECT_FALSE(WriteProfileReport(profile, (dir / "file").string(), &error));
    EXPECT_FALSE(error.empty());
    EXPECT_FALSE(fs::exists(dir / "file" / "index.html.tmp"));
}

} // namespace
} // namespace slvm::vm

#include "slvm/vm/profile_report.h"

#include "slvm/program.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <system_error>
#include <utility>
#include <vector>

namespace slvm::vm {
namespace {

using Line = ShaderProfile::Line;
using LineCounters = std::vector<std::pair<Line, InstructionCounters>>;

constexpr size_t kHottestLines = 20; // rows of the report's "Hottest lines" table
constexpr size_t kKindBars = 12;     // instruction kinds plotted before "other"

double Ratio(uint64_t a, uint64_t b) { return b ? double(a) / double(b) : 0.0; }

std::string Format(const char* format, double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, x);
    return buf;
}

std::string Ms(uint64_t ns) { return Format("%.3f ms", double(ns) / 1e6); }
std::string Percent(double fraction) { return Format("%.1f%%", 100.0 * fraction); }

std::string Escape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char ch : text) {
        switch (ch) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&#39;"; break;
        default: out += ch;
        }
    }
    return out;
}

// Source files by path, each read once; a file that cannot be read is null.
class SourceCache {
public:
    const std::vector<std::string>* Lines(const std::string& path) {
        auto it = files_.find(path);
        if (it == files_.end()) it = files_.emplace(path, Read(path)).first;
        return it->second ? &*it->second : nullptr;
    }
    // The text of line (1-based) of a file, "" when unknown.
    std::string Text(const std::string& path, int line) {
        const std::vector<std::string>* lines = Lines(path);
        if (!lines || line < 1 || size_t(line) > lines->size()) return "";
        return (*lines)[size_t(line) - 1];
    }

private:
    static std::optional<std::vector<std::string>> Read(const std::string& path) {
        if (path.empty()) return std::nullopt;
        std::ifstream in(path, std::ios::binary);
        if (!in) return std::nullopt;
        std::vector<std::string> lines;
        std::string line;
        while (std::getline(in, line)) {
            if (!line.empty() && line.back() == '\r') line.pop_back();
            lines.push_back(std::move(line));
        }
        if (in.bad()) return std::nullopt;
        return lines;
    }
    std::map<std::string, std::optional<std::vector<std::string>>> files_;
};

// The name of file index f of a shader ("" when unknown).
std::string FileName(const ShaderProfile& s, int f) {
    if (f >= 0 && size_t(f) < s.files.size()) return s.files[size_t(f)];
    return f == 0 ? s.file : std::string();
}

std::string Where(const ShaderProfile& s, const Line& line) {
    std::string file = FileName(s, line.file);
    return (file.empty() ? "?" : file) + ":" + std::to_string(line.line);
}

// Where to read file f of a shader: its name as recorded (relative to the
// current directory), else, for a header the preprocessor named as it was
// written in the #include, beside each other file of the shader. "" when
// there is no such file.
std::string SourcePath(const ShaderProfile& s, int f) {
    namespace fs = std::filesystem;
    const std::string name = FileName(s, f);
    std::error_code ec;
    if (name.empty()) return "";
    if (fs::is_regular_file(name, ec)) return name;
    if (fs::path(name).is_absolute()) return "";
    for (const std::string& other : s.files) {
        if (other == name) continue;
        fs::path beside = fs::path(other).parent_path() / name;
        if (fs::is_regular_file(beside, ec)) return beside.string();
    }
    return "";
}

// One shader of the report, with what every part of the page needs of it.
// Files that are one file on disk under two names (the main file as given
// and as the preprocessor resolved it through a symbolic link) count as the
// first of them: files[f] shows in block sameAs[f].
struct ShaderEntry {
    const ShaderProfile* shader = nullptr;
    InstructionCounters total;
    std::vector<std::string> paths; // SourcePath of each file
    std::vector<int> sameAs;        // block of each file
    LineCounters lines;             // by (block, line)
    std::vector<ProfileHint> hints; // their lines by block too
    std::string id;                 // anchor of its section
    // The block of a file index (itself when out of range).
    int Block(int f) const { return f >= 0 && size_t(f) < sameAs.size() ? sameAs[size_t(f)] : f; }
    std::string Path(int f) const { return f >= 0 && size_t(f) < paths.size() ? paths[size_t(f)] : ""; }
};

ShaderEntry MakeEntry(const ShaderProfile& s, const HintFinder* findHints) {
    namespace fs = std::filesystem;
    ShaderEntry e;
    e.shader = &s;
    e.total = s.Total();
    for (size_t f = 0; f < s.files.size(); ++f) {
        e.paths.push_back(SourcePath(s, int(f)));
        int block = int(f);
        for (size_t g = 0; g < f && block == int(f); ++g) {
            std::error_code ec;
            if (!e.paths[f].empty() && !e.paths[g].empty() && fs::equivalent(e.paths[g], e.paths[f], ec))
                block = e.sameAs[g];
        }
        e.sameAs.push_back(block);
    }
    std::map<Line, InstructionCounters> byBlock;
    for (const auto& [line, c] : s.ByLine()) byBlock[{e.Block(line.file), line.line}].Add(c);
    e.lines.assign(byBlock.begin(), byBlock.end());
    if (findHints) {
        e.hints = (*findHints)(s);
        for (ProfileHint& h : e.hints) h.where.file = e.Block(h.where.file);
    }
    return e;
}

// The shaders, the most time first (ties keep the profile's order), and the
// render's shading time: the sum of every shader's own time.
struct Overview {
    std::vector<ShaderEntry> shaders;
    uint64_t renderNanoseconds = 0;
    double Share(uint64_t ns) const { return Ratio(ns, renderNanoseconds); }
};

Overview MakeOverview(const Profile& profile, const HintFinder* findHints) {
    Overview o;
    for (const ShaderProfile& s : profile.shaders) {
        o.shaders.push_back(MakeEntry(s, findHints));
        o.renderNanoseconds += o.shaders.back().total.nanoseconds;
    }
    std::stable_sort(o.shaders.begin(), o.shaders.end(), [](const ShaderEntry& a, const ShaderEntry& b) {
        return a.total.nanoseconds > b.total.nanoseconds;
    });
    for (size_t k = 0; k < o.shaders.size(); ++k) o.shaders[k].id = "s" + std::to_string(k);
    return o;
}

std::string LineId(const ShaderEntry& e, const Line& line) {
    return e.id + "-f" + std::to_string(line.file) + "-l" + std::to_string(line.line);
}

// A source line of some shader with its counts.
struct HotLine {
    const ShaderEntry* entry;
    Line line;
    InstructionCounters c;
};

// The lines that ran, the most time first (then the most executions).
std::vector<HotLine> Hottest(const std::vector<const ShaderEntry*>& entries, size_t n) {
    std::vector<HotLine> all;
    for (const ShaderEntry* e : entries)
        for (const auto& [line, c] : e->lines)
            if (c.executions) all.push_back({e, line, c});
    std::stable_sort(all.begin(), all.end(), [](const HotLine& a, const HotLine& b) {
        if (a.c.nanoseconds != b.c.nanoseconds) return a.c.nanoseconds > b.c.nanoseconds;
        return a.c.executions > b.c.executions;
    });
    if (all.size() > n) all.resize(n);
    return all;
}

std::string Trim(const std::string& text) {
    size_t b = text.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    size_t e = text.find_last_not_of(" \t");
    return text.substr(b, e - b + 1);
}

// A source line in a table of lines: trimmed, a long one cut short (the
// whole line in its tooltip) so that the columns after it stay in sight.
std::string SourceCell(const std::string& line) {
    constexpr size_t kLongest = 56;
    std::string text = Trim(line);
    if (text.size() <= kLongest) return "<td class=\"src\">" + Escape(text) + "</td>";
    return "<td class=\"src\" title=\"" + Escape(text) + "\">" + Escape(text.substr(0, kLongest - 3)) + "...</td>";
}

// A horizontal bar chart: one labelled bar per item, its length
// proportional to its time, its value and share written after it.
struct Bar {
    std::string label;
    uint64_t nanoseconds = 0;
    std::string link; // anchor the bar links to ("" for none)
};

std::string BarChart(const std::vector<Bar>& bars, const Overview& o, const std::string& title) {
    const int width = 960, labelWidth = 280, barWidth = 500, row = 20;
    uint64_t most = 0;
    for (const Bar& b : bars) most = std::max(most, b.nanoseconds);
    const int height = row * int(bars.size()) + 8;
    std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" width=\"" + std::to_string(width) +
                      "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) + " " +
                      std::to_string(height) + "\" role=\"img\" aria-label=\"" + Escape(title) +
                      "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    for (size_t k = 0; k < bars.size(); ++k) {
        const Bar& b = bars[k];
        int y = 4 + row * int(k);
        double w = most ? double(barWidth) * double(b.nanoseconds) / double(most) : 0.0;
        std::string label = b.label.size() > 44 ? b.label.substr(0, 41) + "..." : b.label;
        std::string value = Ms(b.nanoseconds) + " (" + Percent(o.Share(b.nanoseconds)) + ")";
        std::string g = "<g><title>" + Escape(b.label + ": " + value) + "</title>";
        g += "<text x=\"" + std::to_string(labelWidth - 8) + "\" y=\"" + std::to_string(y + 14) +
             "\" text-anchor=\"end\" fill=\"#222\">" + Escape(label) + "</text>";
        g += "<rect x=\"" + std::to_string(labelWidth) + "\" y=\"" + std::to_string(y + 3) + "\" width=\"" +
             Format("%.1f", std::max(w, 1.0)) + "\" height=\"14\" fill=\"#4a78c2\"/>";
        g += "<text x=\"" + Format("%.1f", double(labelWidth) + w + 6) + "\" y=\"" + std::to_string(y + 14) +
             "\" fill=\"#444\">" + Escape(value) + "</text></g>";
        if (!b.link.empty()) g = "<a href=\"#" + Escape(b.link) + "\">" + g + "</a>";
        out += g + "\n";
    }
    return out + "</svg>\n";
}

// Time per instruction kind over every shader: the mnemonic, or "call NAME"
// for a built-in call; the kindBars most expensive, then "other".
std::vector<Bar> KindBars(const Profile& profile) {
    std::map<std::string, uint64_t> byKind;
    for (const ShaderProfile& s : profile.shaders)
        for (size_t i = 0; i < s.instructions.size(); ++i) {
            if (!s.instructions[i].executions) continue;
            std::string kind = i < s.callee.size() && !s.callee[i].empty() ? "call " + s.callee[i]
                               : i < s.ops.size()                           ? std::string(s.ops[i])
                                                                            : std::string("?");
            byKind[kind] += s.instructions[i].nanoseconds;
        }
    std::vector<Bar> bars;
    for (const auto& [kind, ns] : byKind) bars.push_back({kind, ns, ""});
    std::stable_sort(bars.begin(), bars.end(), [](const Bar& a, const Bar& b) { return a.nanoseconds > b.nanoseconds; });
    if (bars.size() > kKindBars + 1) {
        Bar other{"other", 0, ""};
        for (size_t k = kKindBars; k < bars.size(); ++k) other.nanoseconds += bars[k].nanoseconds;
        bars.resize(kKindBars);
        bars.push_back(other);
    }
    return bars;
}

const char* kStyle = R"(body { font: 14px/1.45 sans-serif; margin: 1.5em 2em; color: #222; background: #fff; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { margin-top: 1.8em; border-bottom: 2px solid #ccd; padding-bottom: 0.1em; }
h3 { margin: 1.2em 0 0.4em; }
h4 { margin: 1em 0 0.3em; font-family: monospace; font-size: 1.05em; }
a { color: #2456a4; text-decoration: none; }
table { border-collapse: collapse; }
th, td { padding: 2px 8px; text-align: right; white-space: nowrap; }
th { background: #eef0f5; font-weight: 600; }
th.l, td.l { text-align: left; }
table.lines tr:nth-child(even) td { background: #f7f8fb; }
code, td.code, td.src { font-family: monospace; }
td.src { text-align: left; white-space: pre; tab-size: 4; }
table.annotated { font-size: 12px; }
table.annotated td { padding: 0 6px; }
table.annotated tr.ran td { background: #fffbea; }
table.annotated tr.cold td { color: #888; }
table.annotated tr.cold td.src { color: #333; }
table.annotated td.src { padding-left: 10px; }
td.bar { width: 160px; padding: 0 4px; }
td.bar span { display: block; height: 10px; background: #d9534f; min-width: 1px; }
.mark { color: #b35900; font-weight: bold; cursor: help; }
tr.hinted td.n { background: #ffe3c2; }
.na { color: #a00; font-style: italic; }
.note { color: #555; max-width: 60em; }
ul.hints li { margin-bottom: 0.3em; }
)";

// The annotated-source column headings (the bar and the source last).
const char* kLineHeadings =
    "<tr><th>line</th><th></th><th>time</th><th>share</th><th>executions</th><th>uniform</th><th>varying</th>"
    "<th>SIMD eff.</th><th>points/exec</th><th class=\"l\">time</th><th class=\"l\">source</th></tr>\n";

// One row of the annotated source.
std::string SourceRow(const ShaderEntry& e, const Overview& o, uint64_t hottest, const Line& line,
                      const InstructionCounters* c, const std::string& text, const std::vector<const ProfileHint*>& hints) {
    std::string mark;
    if (!hints.empty()) {
        std::string tip;
        for (const ProfileHint* h : hints) {
            if (!tip.empty()) tip += "\n";
            tip += std::string(GetHintKindInfo(h->kind).title) + ": " + h->text;
        }
        mark = "<span class=\"mark\" title=\"" + Escape(tip) + "\">&#9873;</span>";
    }
    std::string cls = c && c->executions ? "ran" : "cold";
    if (!hints.empty()) cls += " hinted";
    std::string out = "<tr id=\"" + LineId(e, line) + "\" class=\"" + cls + "\"><td class=\"n\">" +
                      (line.line > 0 ? std::to_string(line.line) : std::string("?")) + "</td><td>" + mark + "</td>";
    if (c && c->executions) {
        out += "<td>" + Ms(c->nanoseconds) + "</td><td>" + Percent(o.Share(c->nanoseconds)) + "</td><td>" +
               std::to_string(c->executions) + "</td><td>" + std::to_string(c->uniformExecutions) + "</td><td>" +
               std::to_string(c->varyingExecutions) + "</td><td>" + Percent(Ratio(c->activePoints, c->gridPoints)) +
               "</td><td>" + Format("%.1f", Ratio(c->activePoints, c->executions)) + "</td>";
        out += "<td class=\"bar\"><span style=\"width:" + Format("%.1f", 100.0 * Ratio(c->nanoseconds, hottest)) +
               "%\"></span></td>";
    } else {
        out += "<td colspan=\"8\"></td>";
    }
    return out + "<td class=\"src\">" + Escape(text) + "</td></tr>\n";
}

// A shader's source, file by file (the main file first, then its headers),
// every line with its counts.
std::string AnnotatedSource(const ShaderEntry& e, const Overview& o, uint64_t hottest, SourceCache& sources) {
    const ShaderProfile& s = *e.shader;
    std::map<Line, const InstructionCounters*> counted;
    std::vector<int> fileIndices;
    for (size_t f = 0; f < std::max<size_t>(s.files.size(), 1); ++f)
        if (e.Block(int(f)) == int(f)) fileIndices.push_back(int(f));
    for (const auto& [line, c] : e.lines) {
        counted[line] = &c;
        if (std::find(fileIndices.begin(), fileIndices.end(), line.file) == fileIndices.end())
            fileIndices.push_back(line.file);
    }
    std::map<Line, std::vector<const ProfileHint*>> hinted;
    for (const ProfileHint& h : e.hints) hinted[h.where].push_back(&h);
    auto hintsAt = [&](const Line& line) {
        auto it = hinted.find(line);
        return it == hinted.end() ? std::vector<const ProfileHint*>() : it->second;
    };

    std::string out;
    for (int f : fileIndices) {
        std::string name = FileName(s, f);
        // A file without counts or name (a shader with no recorded file) has nothing to show.
        bool anyCounted = std::any_of(counted.begin(), counted.end(), [&](const auto& kv) { return kv.first.file == f; });
        if (name.empty() && !anyCounted) continue;
        out += "<h4>" + Escape(name.empty() ? "(unknown file)" : name) + (f == 0 ? "" : " <small>(header)</small>") +
               "</h4>\n";
        const std::vector<std::string>* lines = sources.Lines(e.Path(f));
        if (!lines)
            out += "<p class=\"na\">source not available: cannot read " + Escape(name.empty() ? "(no name)" : name) +
                   "; the counted lines follow</p>\n";
        out += "<table class=\"annotated\">\n";
        out += kLineHeadings;
        // Every source line in order; counted lines outside the text (no
        // source, or line numbers past its end) follow in order.
        size_t n = lines ? lines->size() : 0;
        for (size_t k = 1; k <= n; ++k) {
            Line line{f, int(k)};
            auto it = counted.find(line);
            out += SourceRow(e, o, hottest, line, it == counted.end() ? nullptr : it->second, (*lines)[k - 1],
                             hintsAt(line));
        }
        for (const auto& [line, c] : counted)
            if (line.file == f && (line.line < 1 || size_t(line.line) > n))
                out += SourceRow(e, o, hottest, line, c, "", hintsAt(line));
        out += "</table>\n";
    }
    return out;
}

std::string HintList(const ShaderEntry& e) {
    if (e.hints.empty()) return "<p class=\"nohints\">no hints</p>\n";
    std::string out = "<ul class=\"hints\">\n";
    for (const ProfileHint& h : e.hints) {
        out += "<li><b>" + Escape(GetHintKindInfo(h.kind).title) + "</b> at <a href=\"#" + LineId(e, h.where) + "\">" +
               Escape(Where(*e.shader, h.where)) + "</a>";
        if (!h.subject.empty()) out += " (<code>" + Escape(h.subject) + "</code>)";
        out += ": " + Escape(h.text) + " <i>saves about " + Ms(h.savedNanoseconds) + "</i></li>\n";
    }
    return out + "</ul>\n";
}

std::string ShaderSection(const ShaderEntry& e, size_t rank, const Overview& o, uint64_t hottest,
                          SourceCache& sources) {
    const ShaderProfile& s = *e.shader;
    const InstructionCounters& t = e.total;
    std::string out = "<section class=\"shader\" id=\"" + e.id + "\">\n<h2>" + std::to_string(rank + 1) + ". " +
                      Escape(s.name) + (s.file.empty() ? "" : " <small><code>" + Escape(s.file) + "</code></small>") +
                      "</h2>\n";
    out += "<table class=\"summary\"><tr><th>time</th><th>share of shading</th><th>grids</th><th>points</th>"
           "<th>uniform share</th><th>mean SIMD efficiency</th></tr>\n";
    out += "<tr><td>" + Ms(t.nanoseconds) + "</td><td>" + Percent(o.Share(t.nanoseconds)) + "</td><td>" +
           std::to_string(s.runs) + "</td><td>" + std::to_string(s.points) + "</td><td>" +
           Percent(Ratio(t.uniformExecutions, t.executions)) + "</td><td>" +
           Percent(Ratio(t.activePoints, t.gridPoints)) + "</td></tr></table>\n";
    out += "<h3>Hints</h3>\n" + HintList(e);
    out += "<h3>Source</h3>\n" + AnnotatedSource(e, o, hottest, sources);
    return out + "</section>\n";
}

} // namespace

std::string ProfileReportHtml(const Profile& profile) {
    return ProfileReportHtml(profile, [](const ShaderProfile& s) { return FindHints(s); });
}

std::string ProfileReportHtml(const Profile& profile, const HintFinder& findHints) {
    Overview o = MakeOverview(profile, &findHints);
    SourceCache sources;
    std::vector<const ShaderEntry*> entries;
    for (const ShaderEntry& e : o.shaders) entries.push_back(&e);
    std::vector<HotLine> hot = Hottest(entries, kHottestLines);
    uint64_t hottest = 0;
    for (const ShaderEntry& e : o.shaders)
        for (const auto& [line, c] : e.lines) hottest = std::max(hottest, c.nanoseconds);

    std::string out = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
                      "<title>Shader profile</title>\n<style>\n";
    out += kStyle;
    out += "</style></head><body>\n<h1>Shader profile</h1>\n";
    out += "<p class=\"note\">" + std::to_string(o.shaders.size()) + " shader" + (o.shaders.size() == 1 ? "" : "s") +
           ", " + Ms(o.renderNanoseconds) +
           " of shading. Times are each shader's own code: a light run from a surface's <code>illuminance</code> "
           "counts in the light. A share is of the render's shading time (all shaders together). An execution is "
           "one run of an instruction over a grid, <i>uniform</i> when it computed one value for the whole grid; "
           "SIMD efficiency is active points over grid points (a uniform run counts as one of one).</p>\n";

    out += "<h2>Hottest lines</h2>\n";
    if (hot.empty()) {
        out += "<p>No shader code ran.</p>\n";
    } else {
        out += "<table class=\"lines\" id=\"hottest\">\n<tr><th>#</th><th class=\"l\">shader</th><th "
               "class=\"l\">line</th><th class=\"l\">source</th><th>time</th><th>share</th></tr>\n";
        for (size_t k = 0; k < hot.size(); ++k) {
            const HotLine& h = hot[k];
            const ShaderProfile& s = *h.entry->shader;
            out += "<tr><td>" + std::to_string(k + 1) + "</td><td class=\"l\"><a href=\"#" + h.entry->id + "\">" +
                   Escape(s.name) + "</a></td><td class=\"l loc\"><a href=\"#" + LineId(*h.entry, h.line) + "\">" +
                   Escape(Where(s, h.line)) + "</a></td>" + SourceCell(sources.Text(h.entry->Path(h.line.file), h.line.line)) +
                   "<td>" +
                   Ms(h.c.nanoseconds) + "</td><td>" + Percent(o.Share(h.c.nanoseconds)) + "</td></tr>\n";
        }
        out += "</table>\n";
    }

    std::vector<Bar> shaderBars;
    for (const ShaderEntry& e : o.shaders) shaderBars.push_back({e.shader->name, e.total.nanoseconds, e.id});
    out += "<h2>Time per shader</h2>\n";
    out += shaderBars.empty() ? "<p>No shaders ran.</p>\n" : BarChart(shaderBars, o, "time per shader");
    std::vector<Bar> kindBars = KindBars(profile);
    out += "<h2>Time per instruction kind</h2>\n";
    out += kindBars.empty() ? "<p>No instructions ran.</p>\n" : BarChart(kindBars, o, "time per instruction kind");

    for (size_t k = 0; k < o.shaders.size(); ++k) out += ShaderSection(o.shaders[k], k, o, hottest, sources);
    return out + "</body></html>\n";
}

bool WriteProfileReport(const Profile& profile, const std::string& dir, std::string* error) {
    namespace fs = std::filesystem;
    auto fail = [&](const std::string& why) {
        if (error) *error = why;
        return false;
    };
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return fail("cannot create " + dir + ": " + ec.message());
    if (!fs::is_directory(dir, ec)) return fail(dir + " is not a directory");
    const fs::path path = fs::path(dir) / "index.html";
    const fs::path temp = fs::path(dir) / "index.html.tmp";
    const std::string html = ProfileReportHtml(profile);
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (!f) return fail("cannot write " + temp.string());
    bool ok = std::fwrite(html.data(), 1, html.size(), f) == html.size();
    if (std::fclose(f) != 0) ok = false;
    if (ok) {
        fs::rename(temp, path, ec);
        ok = !ec;
    }
    if (!ok) {
        fs::remove(temp, ec);
        return fail("cannot write " + path.string());
    }
    return true;
}

std::string ProfileSummary(const Profile& profile, size_t linesPerShader) {
    Overview o = MakeOverview(profile, nullptr);
    SourceCache sources;
    std::string out = "  " + std::to_string(o.shaders.size()) + " shader" + (o.shaders.size() == 1 ? "" : "s") +
                      ", " + Ms(o.renderNanoseconds) + " of shading\n";
    for (const ShaderEntry& e : o.shaders) {
        const ShaderProfile& s = *e.shader;
        out += "  " + s.name + (s.file.empty() ? "" : " (" + s.file + ")") + ": " + Ms(e.total.nanoseconds) + ", " +
               Percent(o.Share(e.total.nanoseconds)) + ", " + std::to_string(s.runs) + " grids, " +
               std::to_string(s.points) + " points\n";
        for (const HotLine& h : Hottest({&e}, linesPerShader)) {
            // The shader's own file is named above its lines; a header is named with each.
            std::string where = h.line.file == 0 ? "line " + std::to_string(h.line.line) : Where(s, h.line);
            std::string text = Trim(sources.Text(h.entry->Path(h.line.file), h.line.line));
            if (text.size() > 48) text = text.substr(0, 45) + "...";
            char buf[512];
            std::snprintf(buf, sizeof buf, "    %-12s %12s %6s  uniform %6s  SIMD %6s  %s\n", where.c_str(),
                          Ms(h.c.nanoseconds).c_str(), Percent(o.Share(h.c.nanoseconds)).c_str(),
                          Percent(Ratio(h.c.uniformExecutions, h.c.executions)).c_str(),
                          Percent(Ratio(h.c.activePoints, h.c.gridPoints)).c_str(), text.c_str());
            out += buf;
        }
        std::vector<ProfileHint> hints = FindHints(s);
        for (size_t k = 0; k < hints.size() && k < linesPerShader; ++k) {
            const ProfileHint& h = hints[k];
            std::string where = h.where.file == 0 ? "line " + std::to_string(h.where.line) : Where(s, h.where);
            out += "    hint " + where + ": " + std::string(GetHintKindInfo(h.kind).title) + " (" + h.subject +
                   "), saves about " + Ms(h.savedNanoseconds) + "\n";
        }
        if (hints.size() > linesPerShader)
            out += "    ... " + std::to_string(hints.size() - linesPerShader) + " more hints in the report\n";
    }
    return out;
}

} // namespace slvm::vm

#include "slvm/vm/profile.h"

#include "slvm/program.h"
#include "slvm/vm/profile_hints.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <tuple>

namespace slvm::vm {

void InstructionCounters::Add(const InstructionCounters& o) {
    executions += o.executions;
    uniformExecutions += o.uniformExecutions;
    varyingExecutions += o.varyingExecutions;
    activePoints += o.activePoints;
    gridPoints += o.gridPoints;
    nanoseconds += o.nanoseconds;
    varyingInput |= o.varyingInput;
    inputsDiffer |= o.inputsDiffer;
}

std::vector<std::pair<ShaderProfile::Line, InstructionCounters>> ShaderProfile::ByLine() const {
    std::map<Line, InstructionCounters> byLine;
    for (size_t i = 0; i < instructions.size() && i < lines.size(); ++i)
        byLine[{i < fileOf.size() ? fileOf[i] : 0, lines[i]}].Add(instructions[i]);
    return {byLine.begin(), byLine.end()};
}

InstructionCounters ShaderProfile::Total() const {
    InstructionCounters sum;
    for (const InstructionCounters& c : instructions) sum.Add(c);
    return sum;
}

ShaderProfile& Profile::For(const Program& prog) {
    for (auto& s : shaders)
        if (s.program == &prog) return s;
    ShaderProfile& s = shaders.emplace_back();
    s.name = prog.name;
    s.program = &prog;
    s.instructions.resize(prog.code.size());
    for (const Instruction& ins : prog.code) {
        s.lines.push_back(ins.line);
        s.ops.push_back(GetOpcodeInfo(ins.op).name);
        s.fileOf.push_back(ins.file);
        s.match.push_back(ins.match);
        bool call = ins.op == Opcode::call_ && !ins.args.empty() && ins.args[0] >= 0 &&
                    size_t(ins.args[0]) < prog.builtins.size();
        s.callee.push_back(call ? prog.builtins[size_t(ins.args[0])].name : std::string());
    }
    s.files = prog.files;
    s.hints = prog.hints;
    s.checkInputs.assign(prog.code.size(), 0);
    for (const CodeHint& h : prog.hints)
        if (h.kind == HintKind::uniform_recomputed || h.kind == HintKind::builtin_uniform_form)
            for (int32_t pc : h.pcs)
                if (pc >= 0 && size_t(pc) < prog.code.size()) s.checkInputs[size_t(pc)] = 1;
    if (!prog.files.empty()) s.file = prog.files.front();
    return s;
}

namespace {

std::string Row(const InstructionCounters& c) {
    char buf[200];
    double eff = c.gridPoints ? 100.0 * double(c.activePoints) / double(c.gridPoints) : 0.0;
    std::snprintf(buf, sizeof buf, "%10llu %9llu %9llu %6.1f%% %12.3f", (unsigned long long)c.executions,
                  (unsigned long long)c.uniformExecutions, (unsigned long long)c.varyingExecutions, eff,
                  double(c.nanoseconds) / 1e3);
    return buf;
}

std::string Json(const InstructionCounters& c) {
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "\"executions\":%llu,\"uniform\":%llu,\"varying\":%llu,\"activePoints\":%llu,"
                  "\"gridPoints\":%llu,\"nanoseconds\":%llu",
                  (unsigned long long)c.executions, (unsigned long long)c.uniformExecutions,
                  (unsigned long long)c.varyingExecutions, (unsigned long long)c.activePoints,
                  (unsigned long long)c.gridPoints, (unsigned long long)c.nanoseconds);
    return buf;
}

std::string JsonString(const std::string& s) {
    std::string out = "\"";
    for (char ch : s) {
        if (ch == '"' || ch == '\\') {
            out += '\\';
            out += ch;
        } else if (static_cast<unsigned char>(ch) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", unsigned(static_cast<unsigned char>(ch)));
            out += buf;
        } else {
            out += ch;
        }
    }
    return out + "\"";
}

std::string FileName(const ShaderProfile& s, int file) {
    return file >= 0 && size_t(file) < s.files.size() ? s.files[size_t(file)] : s.file;
}

} // namespace

std::string Profile::ToText() const {
    std::string out;
    for (const ShaderProfile& s : shaders) {
        out += "shader " + s.name + "\n";
        out += "  line      execs   uniform   varying active   time(us)\n";
        for (auto& [line, c] : s.ByLine()) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "  %4d ", line.line);
            out += buf + Row(c) + "\n";
        }
        out += "  pc  op            execs   uniform   varying active   time(us)\n";
        for (size_t i = 0; i < s.instructions.size(); ++i) {
            const InstructionCounters& c = s.instructions[i];
            if (!c.executions) continue;
            char buf[64];
            std::snprintf(buf, sizeof buf, "  %3zu %-10s", i,
                          std::string(s.ops[i]).c_str());
            out += buf + Row(c) + "\n";
        }
    }
    return out;
}

std::string Profile::ToJson() const {
    std::string out = "{\"shaders\":[";
    for (size_t k = 0; k < shaders.size(); ++k) {
        const ShaderProfile& s = shaders[k];
        if (k) out += ",";
        out += "{\"name\":" + JsonString(s.name) + ",\"file\":" + JsonString(s.file) +
               ",\"runs\":" + std::to_string(s.runs) + ",\"points\":" + std::to_string(s.points) + ",\"instructions\":[";
        for (size_t i = 0; i < s.instructions.size(); ++i) {
            if (i) out += ",";
            out += "{\"pc\":" + std::to_string(i) + ",\"op\":" +
                   JsonString(std::string(s.ops[i])) +
                   ",\"line\":" + std::to_string(s.lines[i]) + "," + Json(s.instructions[i]) + "}";
        }
        out += "],\"lines\":[";
        bool first = true;
        for (auto& [line, c] : s.ByLine()) {
            if (!first) out += ",";
            first = false;
            out += "{\"file\":" + JsonString(FileName(s, line.file)) + ",\"line\":" + std::to_string(line.line) +
                   "," + Json(c) + "}";
        }
        out += "],\"hints\":[";
        first = true;
        for (const ProfileHint& h : FindHints(s)) {
            if (!first) out += ",";
            first = false;
            out += "{\"kind\":" + JsonString(std::string(GetHintKindInfo(h.kind).name)) +
                   ",\"file\":" + JsonString(FileName(s, h.where.file)) + ",\"line\":" + std::to_string(h.where.line) +
                   ",\"subject\":" + JsonString(h.subject) + ",\"savedNanoseconds\":" +
                   std::to_string(h.savedNanoseconds) + ",\"text\":" + JsonString(h.text) + "}";
        }
        out += "]}";
    }
    return out + "]}";
}

void Profile::Merge(const Profile& other) {
    for (const ShaderProfile& o : other.shaders) {
        auto key = [](const ShaderProfile& s) { return std::tie(s.name, s.file); };
        auto it = std::find_if(shaders.begin(), shaders.end(), [&](const ShaderProfile& s) {
            return key(s) == key(o) && s.lines == o.lines && s.ops == o.ops && s.fileOf == o.fileOf &&
                   s.files == o.files;
        });
        if (it == shaders.end()) {
            // Keep (name, file) order; equal keys with other code go after their peers.
            auto at = std::upper_bound(shaders.begin(), shaders.end(), o,
                                       [&](const ShaderProfile& a, const ShaderProfile& b) { return key(a) < key(b); });
            it = shaders.insert(at, o);
            it->program = nullptr;
            continue;
        }
        for (size_t i = 0; i < it->instructions.size() && i < o.instructions.size(); ++i)
            it->instructions[i].Add(o.instructions[i]);
        it->runs += o.runs;
        it->points += o.points;
    }
}

std::string Profile::TopLines(size_t n) const {
    struct Entry {
        const ShaderProfile* shader;
        ShaderProfile::Line line;
        InstructionCounters c;
    };
    std::vector<Entry> all;
    for (const ShaderProfile& s : shaders)
        for (auto& [line, c] : s.ByLine())
            if (c.executions) all.push_back({&s, line, c});
    std::stable_sort(all.begin(), all.end(), [](const Entry& a, const Entry& b) {
        if (a.c.nanoseconds != b.c.nanoseconds) return a.c.nanoseconds > b.c.nanoseconds;
        return a.c.executions > b.c.executions;
    });
    std::string out = "  shader:line                         time(ms)      execs  uniform  varying active\n";
    for (size_t k = 0; k < all.size() && k < n; ++k) {
        const Entry& e = all[k];
        const std::string file = FileName(*e.shader, e.line.file);
        std::string where = e.shader->name + " " + file + ":" + std::to_string(e.line.line);
        if (where.size() > 34) where = "..." + where.substr(where.size() - 31);
        double eff = e.c.gridPoints ? 100.0 * double(e.c.activePoints) / double(e.c.gridPoints) : 0.0;
        char buf[256];
        std::snprintf(buf, sizeof buf, "  %-34s %10.3f %10llu %8llu %8llu %5.1f%%\n", where.c_str(),
                      double(e.c.nanoseconds) / 1e6, (unsigned long long)e.c.executions,
                      (unsigned long long)e.c.uniformExecutions, (unsigned long long)e.c.varyingExecutions, eff);
        out += buf;
    }
    return out;
}

} // namespace slvm::vm

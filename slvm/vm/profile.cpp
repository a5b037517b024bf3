#include "slvm/vm/profile.h"

#include "slvm/program.h"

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
}

std::vector<std::pair<int, InstructionCounters>> ShaderProfile::ByLine() const {
    std::map<int, InstructionCounters> lines;
    for (size_t i = 0; i < instructions.size() && i < this->lines.size(); ++i)
        lines[this->lines[i]].Add(instructions[i]);
    return {lines.begin(), lines.end()};
}

ShaderProfile& Profile::For(const Program& prog) {
    for (auto& s : shaders)
        if (s.program == &prog) return s;
    shaders.emplace_back();
    shaders.back().name = prog.name;
    shaders.back().program = &prog;
    shaders.back().instructions.resize(prog.code.size());
    for (const Instruction& ins : prog.code) {
        shaders.back().lines.push_back(ins.line);
        shaders.back().ops.push_back(GetOpcodeInfo(ins.op).name);
    }
    if (!prog.files.empty()) shaders.back().file = prog.files.front();
    return shaders.back();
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

} // namespace

std::string Profile::ToText() const {
    std::string out;
    for (const ShaderProfile& s : shaders) {
        out += "shader " + s.name + "\n";
        out += "  line      execs   uniform   varying active   time(us)\n";
        for (auto& [line, c] : s.ByLine()) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "  %4d ", line);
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
        out += "{\"name\":" + JsonString(s.name) + ",\"file\":" + JsonString(s.file) + ",\"instructions\":[";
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
            out += "{\"line\":" + std::to_string(line) + "," + Json(c) + "}";
        }
        out += "]}";
    }
    return out + "]}";
}

void Profile::Merge(const Profile& other) {
    for (const ShaderProfile& o : other.shaders) {
        auto key = [](const ShaderProfile& s) { return std::tie(s.name, s.file); };
        auto it = std::find_if(shaders.begin(), shaders.end(), [&](const ShaderProfile& s) {
            return key(s) == key(o) && s.lines == o.lines && s.ops == o.ops;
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
    }
}

std::string Profile::TopLines(size_t n) const {
    struct Entry {
        const ShaderProfile* shader;
        int line;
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
        std::string where = e.shader->name + " " + e.shader->file + ":" + std::to_string(e.line);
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

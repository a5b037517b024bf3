#include "slvm/vm/profile_hints.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

namespace slvm::vm {

namespace {

// A varying if part whose points are at most this share active is sparse.
constexpr double kSparse = 0.25;

std::string Time(double ns) {
    char buf[32];
    if (ns >= 1e6) std::snprintf(buf, sizeof buf, "%.3f ms", ns / 1e6);
    else std::snprintf(buf, sizeof buf, "%.1f us", ns / 1e3);
    return buf;
}

std::string Percent(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * x);
    return buf;
}

class HintSizer {
public:
    HintSizer(const ShaderProfile& s, double minShare)
        : s_(s), total_(double(s.Total().nanoseconds)), minShare_(minShare) {}

    std::vector<ProfileHint> Run() {
        // A function expanded at several calls gives one site per copy: one
        // hint covers them all.
        std::map<std::tuple<HintKind, int, int, std::string>, std::vector<const CodeHint*>> groups;
        for (const CodeHint& h : s_.hints)
            if (Valid(h)) groups[{h.kind, h.file, h.line, h.subject}].push_back(&h);
        for (auto& [key, sites] : groups) {
            switch (std::get<0>(key)) {
            case HintKind::uniform_variable: UniformVariable(sites); break;
            case HintKind::loop_invariant: LoopInvariant(sites); break;
            case HintKind::uniform_recomputed:
            case HintKind::builtin_uniform_form: EqualInputs(sites); break;
            case HintKind::sparse_if: break;
            }
        }
        SparseIfs();
        std::stable_sort(hints_.begin(), hints_.end(), [](const ProfileHint& a, const ProfileHint& b) {
            return a.savedNanoseconds > b.savedNanoseconds;
        });
        return std::move(hints_);
    }

private:
    bool Valid(const CodeHint& h) const {
        size_t n = s_.instructions.size();
        for (int32_t pc : h.pcs)
            if (pc < 0 || size_t(pc) >= n) return false;
        return h.anchor < 0 || size_t(h.anchor) < n;
    }
    ShaderProfile::Line LineOf(size_t pc) const { return {pc < s_.fileOf.size() ? s_.fileOf[pc] : 0, s_.lines[pc]}; }
    const InstructionCounters& At(size_t pc) const { return s_.instructions[pc]; }
    // Time a varying instruction would save running once per grid.
    double OncePerGridSaving(const InstructionCounters& c) const {
        if (!c.varyingExecutions || !c.activePoints) return 0;
        double perPoint = double(c.nanoseconds) / double(c.activePoints);
        return std::max(0.0, double(c.nanoseconds) - perPoint * double(c.executions));
    }
    void Add(HintKind kind, ShaderProfile::Line where, std::string subject, std::string text, double saved,
             double share) {
        // minShare 0 lists every site the counts size (its measured saving
        // may round to nothing on a fast machine); otherwise a hint must
        // save that share of the shader's time.
        if (minShare_ > 0 && (saved <= 0 || saved < minShare_ * total_)) return;
        ProfileHint h;
        h.kind = kind;
        h.where = where;
        h.subject = std::move(subject);
        h.text = std::move(text);
        h.savedNanoseconds = uint64_t(saved);
        h.share = share;
        hints_.push_back(std::move(h));
    }
    std::string LineList(const std::set<ShaderProfile::Line>& lines) const {
        std::string out;
        for (const ShaderProfile::Line& l : lines) out += (out.empty() ? "" : ", ") + std::to_string(l.line);
        return out;
    }

    using Sites = std::vector<const CodeHint*>;

    static std::vector<int32_t> Pcs(const Sites& sites) {
        std::vector<int32_t> pcs;
        for (const CodeHint* h : sites) pcs.insert(pcs.end(), h->pcs.begin(), h->pcs.end());
        std::sort(pcs.begin(), pcs.end());
        pcs.erase(std::unique(pcs.begin(), pcs.end()), pcs.end());
        return pcs;
    }

    void UniformVariable(const Sites& sites) {
        const CodeHint& h = *sites.front();
        std::set<ShaderProfile::Line> lines;
        uint64_t becoming = 0;
        double saved = 0;
        for (int32_t pc : Pcs(sites)) {
            const InstructionCounters& c = At(size_t(pc));
            if (!c.varyingExecutions) continue;
            lines.insert(LineOf(size_t(pc)));
            becoming += c.varyingExecutions;
            saved += OncePerGridSaving(c);
        }
        if (!becoming) return;
        uint64_t onLines = 0;
        for (size_t pc = 0; pc < s_.instructions.size(); ++pc)
            if (lines.count(LineOf(pc))) onLines += At(pc).varyingExecutions;
        double share = onLines ? double(becoming) / double(onLines) : 0;
        Add(h.kind, {h.file, h.line}, h.subject,
            "'" + h.subject + "' is declared varying but only ever receives uniform values: declare it uniform. " +
                Percent(share) + " of the varying executions on line" + (lines.size() > 1 ? "s " : " ") +
                LineList(lines) + " would run once per grid instead of once per point, saving about " + Time(saved) +
                ".",
            saved, share);
    }

    void LoopInvariant(const Sites& sites) {
        const CodeHint& h = *sites.front();
        double saved = 0, runs = 0, entries = 0;
        for (const CodeHint* site : sites) {
            if (site->anchor < 0) continue;
            const double in = double(At(size_t(site->anchor)).executions);
            if (in <= 0) continue;
            double most = 0;
            for (int32_t pc : site->pcs) {
                const InstructionCounters& c = At(size_t(pc));
                if (!c.executions) continue;
                saved += double(c.nanoseconds) * std::max(0.0, 1.0 - in / double(c.executions));
                most = std::max(most, double(c.executions));
            }
            entries += in;
            runs += most;
        }
        if (entries <= 0) return;
        char per[32];
        std::snprintf(per, sizeof per, "%.1f", runs / entries);
        const bool light = s_.ops[size_t(h.anchor)] == "illuminance";
        Add(h.kind, {h.file, h.line}, h.subject,
            "'" + h.subject + "' does not depend on the " + (light ? "illuminance loop" : "loop") + " at line " +
                std::to_string(s_.lines[size_t(h.anchor)]) + ", yet it is computed " + per +
                " times per entry: compute it once before the loop, saving about " + Time(saved) + ".",
            saved, entries / std::max(runs, 1.0));
    }

    void EqualInputs(const Sites& sites) {
        const CodeHint& h = *sites.front();
        double saved = 0;
        uint64_t varying = 0;
        for (int32_t pc : Pcs(sites)) {
            const InstructionCounters& c = At(size_t(pc));
            if (!c.varyingExecutions || !c.varyingInput || c.inputsDiffer) continue;
            saved += OncePerGridSaving(c);
            varying += c.varyingExecutions;
        }
        if (!varying) return;
        const bool call = h.kind == HintKind::builtin_uniform_form;
        std::string text = call ? "'" + h.subject + "' is called with varying arguments that held one value at every "
                                  "point of every grid (" + std::to_string(varying) +
                                  " runs): pass uniform values so its uniform form runs once per grid, saving about "
                                : "'" + h.subject + "' is computed per point from varying values that held one "
                                  "value at every point of every grid (" + std::to_string(varying) +
                                  " runs): make them uniform so it is computed once per grid, saving about ";
        Add(h.kind, {h.file, h.line}, h.subject, text + Time(saved) + ".", saved, 1.0);
    }

    // The part [begin, end) of a varying if: its points' efficiency and
    // the time its cheap instructions spend sweeping inactive points
    // (a built-in visits the active points only, so calls are left out).
    void SparsePart(size_t ifPc, size_t begin, size_t end, const char* part) {
        uint64_t active = 0, grid = 0;
        double time = 0, sweep = 0;
        for (size_t pc = begin; pc < end; ++pc) {
            const InstructionCounters& c = At(pc);
            if (!c.varyingExecutions) continue;
            active += c.activePoints;
            grid += c.gridPoints;
            time += double(c.nanoseconds);
        }
        if (!grid) return;
        const double eff = double(active) / double(grid);
        if (eff > kSparse) return;
        for (size_t pc = begin; pc < end; ++pc) {
            const InstructionCounters& c = At(pc);
            if (c.varyingExecutions && s_.ops[pc] != "call") sweep += double(c.nanoseconds) * (1.0 - eff);
        }
        size_t before = hints_.size();
        Add(HintKind::sparse_if, LineOf(ifPc), "if",
            std::string("the ") + part + " part of this varying if runs with " + Percent(eff) +
                " of the grid's points active (" + std::to_string(At(ifPc).varyingExecutions) +
                " grids entered it); its " + Time(time) + " include about " + Time(sweep) +
                " spent on inactive points: test a uniform condition first, or move the work out of the if.",
            sweep, eff);
        if (hints_.size() > before) reported_.push_back({begin, end});
    }

    void SparseIfs() {
        const size_t n = s_.instructions.size();
        for (size_t pc = 0; pc < n; ++pc) {
            if (s_.ops[pc] != "if" || !At(pc).varyingExecutions || pc >= s_.match.size()) continue;
            bool inside = false;
            for (auto [b, e] : reported_) inside |= pc >= b && pc < e;
            if (inside) continue;
            int mid = s_.match[pc];
            if (mid <= int(pc) || size_t(mid) >= n) continue;
            SparsePart(pc, pc + 1, size_t(mid), "then");
            if (s_.ops[size_t(mid)] == "else" && s_.match[size_t(mid)] > mid && size_t(s_.match[size_t(mid)]) < n)
                SparsePart(pc, size_t(mid) + 1, size_t(s_.match[size_t(mid)]), "else");
        }
    }

    const ShaderProfile& s_;
    const double total_;
    const double minShare_;
    std::vector<ProfileHint> hints_;
    std::vector<std::pair<size_t, size_t>> reported_;
};

} // namespace

std::vector<ProfileHint> FindHints(const ShaderProfile& shader, double minShare) {
    if (shader.lines.size() != shader.instructions.size() || shader.ops.size() != shader.instructions.size())
        return {};
    return HintSizer(shader, minShare).Run();
}

} // namespace slvm::vm

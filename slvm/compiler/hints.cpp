#include "slvm/compiler/hints.h"

#include "slvm/compiler/optimize.h"
#include "slvm/compiler/storage.h"

#include <algorithm>
#include <functional>
#include <map>
#include <tuple>

namespace slvm::compiler {

namespace {

using Segment = std::vector<Instruction>;

// Instructions that compute data (everything but the structured control).
bool IsData(Opcode op) { return op != Opcode::nop_ && !IsControl(op); }

bool IsCopy(Opcode op) { return op == Opcode::mov_ || op == Opcode::promote_; }

// Whether ins runs once per point with these storage classes (the
// interpreter's rule: a data instruction with any varying register, a
// conditional with a varying condition).
bool RunsVarying(const Program& p, const Instruction& ins) {
    if (ins.op == Opcode::if_ || ins.op == Opcode::looptest_) return p.registers[size_t(ins.args[0])].varying;
    if (!IsData(ins.op)) return false;
    bool v = false;
    ForEachRegister(p, ins, [&](int r, bool) { v |= p.registers[size_t(r)].varying; });
    return v;
}

// The builder with the registers that relax(r) selects inferred instead of
// declared (a parameter then stays uniform), storage classes inferred again.
ProgramBuilder Relaxed(const ProgramBuilder& b, const std::function<bool(size_t)>& relax) {
    ProgramBuilder c = b;
    for (size_t r = 0; r < c.info.size(); ++r)
        if (relax(r)) c.info[r].declared = StorageSpec::None;
    InferStorage(c, nullptr);
    return c;
}

std::string Subject(const ProgramBuilder& b, int reg) {
    if (reg < 0) return "";
    const RegInfo& info = b.info[size_t(reg)];
    if (info.isTemp && info.expr) return SourceText(*info.expr);
    return b.prog.registers[size_t(reg)].name;
}

const BuiltinRef* Callee(const Program& p, const Instruction& ins) {
    return ins.op == Opcode::call_ ? &p.builtins[size_t(ins.args[0])] : nullptr;
}

class SiteFinder {
public:
    SiteFinder(const ProgramBuilder& b, Program& out)
        : b_(b), out_(out), seg_(b.segments.back()), base_(out.bodyBegin) {}

    void Run() {
        std::vector<char> covered(seg_.size(), 0);
        UniformVariables(covered);
        LoopInvariants();
        EqualInputs(covered);
    }

private:
    // Declared-varying locals that would be inferred uniform (all relaxed
    // together: one may only receive another's values). Each lists the
    // instructions that would run once per grid because of it: those using
    // it and, downstream, those using what they compute.
    void UniformVariables(std::vector<char>& covered) {
        const auto& regs = b_.prog.registers;
        std::vector<char> inBody(regs.size(), 0);
        for (const Instruction& ins : seg_) ForEachRegister(b_.prog, ins, [&](int r, bool) { inBody[size_t(r)] = 1; });
        auto candidate = [&](size_t r) {
            return inBody[r] && regs[r].kind == RegisterKind::Local && b_.info[r].declared == StorageSpec::Varying &&
                   regs[r].type.base != BaseType::String;
        };
        bool any = false;
        for (size_t r = 0; r < regs.size() && !any; ++r) any = candidate(r);
        if (!any) return;
        ProgramBuilder c = Relaxed(b_, candidate);
        for (size_t r = 0; r < regs.size(); ++r) {
            if (!candidate(r) || c.prog.registers[r].varying) continue;
            CodeHint h;
            h.kind = HintKind::uniform_variable;
            h.file = b_.info[r].loc.file;
            h.line = b_.info[r].loc.line;
            h.col = b_.info[r].loc.col;
            h.subject = regs[r].name;
            // The instructions that would turn uniform downstream of r.
            std::vector<char> tainted(regs.size(), 0), flips(seg_.size(), 0);
            tainted[r] = 1;
            for (bool changed = true; changed;) {
                changed = false;
                for (size_t i = 0; i < seg_.size(); ++i) {
                    if (flips[i] || !RunsVarying(b_.prog, seg_[i]) || RunsVarying(c.prog, seg_[i])) continue;
                    bool touches = false;
                    ForEachRegister(b_.prog, seg_[i], [&](int x, bool) { touches |= tainted[size_t(x)] != 0; });
                    if (!touches) continue;
                    flips[i] = 1;
                    changed = true;
                    ForEachRegister(b_.prog, seg_[i], [&](int x, bool w) {
                        if (w) tainted[size_t(x)] = 1;
                    });
                }
            }
            for (size_t i = 0; i < seg_.size(); ++i)
                if (flips[i]) {
                    h.pcs.push_back(int32_t(base_ + int(i)));
                    covered[i] = 1;
                }
            if (!h.pcs.empty()) out_.hints.push_back(std::move(h));
        }
    }

    // Pure computations in a loop or illuminance body whose sources the
    // body never writes (or only writes by other such computations).
    void LoopInvariants() {
        std::vector<char> claimed(seg_.size(), 0);
        std::vector<int> readers(b_.prog.registers.size(), 0); // reads anywhere in the body
        for (const Instruction& ins : seg_)
            ForEachRegister(b_.prog, ins, [&](int r, bool w) {
                if (!w) ++readers[size_t(r)];
            });
        for (size_t o = 0; o < seg_.size(); ++o) {
            Opcode op = seg_[o].op;
            if (op != Opcode::loop_ && op != Opcode::illuminance_) continue;
            int close = out_.code[size_t(base_) + o].match - base_;
            if (close <= int(o) || size_t(close) >= seg_.size()) continue;
            Region(o, size_t(close), op == Opcode::illuminance_, claimed);
        }
    }

    void Region(size_t open, size_t close, bool illuminance, std::vector<char>& claimed) {
        const auto& regs = b_.prog.registers;
        std::vector<int> writes(regs.size(), 0), writer(regs.size(), -1), firstRead(regs.size(), int(close));
        for (size_t k = open + 1; k < close; ++k)
            ForEachRegister(b_.prog, seg_[k], [&](int r, bool w) {
                if (!w) {
                    firstRead[size_t(r)] = std::min(firstRead[size_t(r)], int(k));
                    return;
                }
                ++writes[size_t(r)];
                writer[size_t(r)] = int(k);
            });
        if (illuminance) // each light sets L and Cl
            for (size_t r = 0; r < regs.size(); ++r)
                if (regs[r].kind == RegisterKind::Global && (regs[r].name == "L" || regs[r].name == "Cl"))
                    writes[r] += 2;
        std::vector<char> inv(seg_.size(), 0);
        for (bool changed = true; changed;) {
            changed = false;
            for (size_t k = open + 1; k < close; ++k) {
                const Instruction& ins = seg_[k];
                if (inv[k] || claimed[k]) continue;
                const BuiltinRef* callee = Callee(b_.prog, ins);
                if (!(PureComputation(b_.prog, ins) || ins.op == Opcode::mov_)) continue;
                if (callee && (callee->name == "random" || BuiltinImpliesVarying(*callee))) continue;
                int d = SingleDest(b_.prog, ins);
                if (d < 0 || writes[size_t(d)] != 1) continue;
                bool ok = true;
                ForEachRegister(b_.prog, ins, [&](int r, bool w) {
                    if (w) return;
                    int n = writes[size_t(r)];
                    if (n == 0) return;
                    int at = writer[size_t(r)];
                    if (n != 1 || at < 0 || !inv[size_t(at)] || at >= int(k)) ok = false;
                });
                // The destination must not be read before it is set (that
                // read sees the previous iteration's value).
                if (!ok || firstRead[size_t(d)] < int(k)) continue;
                inv[k] = 1;
                changed = true;
            }
        }
        // Roots: invariant values read by code that is not invariant, or
        // kept in a named variable.
        std::vector<int> readByOther(regs.size(), 0);
        for (size_t k = 0; k < seg_.size(); ++k) {
            if (k > open && k < close && inv[k]) continue;
            ForEachRegister(b_.prog, seg_[k], [&](int r, bool w) {
                if (!w) readByOther[size_t(r)] = 1;
            });
        }
        for (size_t k = close; k-- > open + 1;) {
            if (!inv[k] || claimed[k]) continue;
            int d = SingleDest(b_.prog, seg_[k]);
            if (!readByOther[size_t(d)] && b_.info[size_t(d)].isTemp) continue;
            std::vector<int32_t> chain;
            bool computes = false, readsVariable = false;
            std::function<void(size_t)> collect = [&](size_t at) {
                if (claimed[at]) return;
                claimed[at] = 1;
                chain.push_back(int32_t(base_ + int(at)));
                computes |= !IsCopy(seg_[at].op);
                ForEachRegister(b_.prog, seg_[at], [&](int r, bool w) {
                    if (w) return;
                    if (writes[size_t(r)] == 1 && inv[size_t(writer[size_t(r)])]) collect(size_t(writer[size_t(r)]));
                    else if (regs[size_t(r)].kind != RegisterKind::Constant) readsVariable = true;
                });
            };
            collect(k);
            if (!computes || !readsVariable) continue; // a copy, or constants the optimizer folds
            std::sort(chain.begin(), chain.end());
            // Name the computation, not the copy that converts its result.
            size_t at = k;
            while (IsCopy(seg_[at].op)) {
                int src = seg_[at].args[1];
                if (writes[size_t(src)] != 1 || !inv[size_t(writer[size_t(src)])]) break;
                at = size_t(writer[size_t(src)]);
            }
            CodeHint h;
            h.kind = HintKind::loop_invariant;
            h.file = seg_[at].file;
            h.line = seg_[at].line;
            h.col = seg_[at].col;
            h.subject = Subject(b_, SingleDest(b_.prog, seg_[at]));
            h.pcs = std::move(chain);
            h.anchor = int32_t(base_ + int(open));
            out_.hints.push_back(std::move(h));
        }
    }

    // Varying instructions none of whose varying sources is varying by
    // nature (a global, a light, a varying condition): only declarations
    // make them varying, so on grids where those values are the same at
    // every point (the profile checks) a uniform declaration computes them
    // once. Grouped per line, calls apart.
    void EqualInputs(const std::vector<char>& covered) {
        const auto& regs = b_.prog.registers;
        auto declaredOnly = [&](size_t r) {
            if (b_.info[r].declared != StorageSpec::Varying) return false;
            return regs[r].kind == RegisterKind::Local || (regs[r].kind == RegisterKind::Parameter && !regs[r].output);
        };
        bool any = false;
        for (size_t r = 0; r < regs.size() && !any; ++r) any = declaredOnly(r);
        if (!any) return; // everything varying is varying by nature
        ProgramBuilder c = Relaxed(b_, declaredOnly);
        std::map<std::tuple<int, int, bool>, size_t> byLine; // (file, line, call) -> hint
        for (size_t k = 0; k < seg_.size(); ++k) {
            const Instruction& ins = seg_[k];
            if (covered[k] || !IsData(ins.op) || IsCopy(ins.op) || !RunsVarying(b_.prog, ins)) continue;
            const BuiltinRef* callee = Callee(b_.prog, ins);
            if (callee && (callee->name == "printf" || BuiltinImpliesVarying(*callee))) continue;
            bool anyVarying = false, byNature = false;
            ForEachRegister(b_.prog, ins, [&](int r, bool w) {
                if (w || !regs[size_t(r)].varying) return;
                anyVarying = true;
                byNature |= c.prog.registers[size_t(r)].varying;
            });
            if (!anyVarying || byNature) continue;
            auto key = std::make_tuple(ins.file, ins.line, callee != nullptr);
            auto [it, added] = byLine.try_emplace(key, out_.hints.size());
            if (added) {
                CodeHint h;
                h.kind = callee ? HintKind::builtin_uniform_form : HintKind::uniform_recomputed;
                h.file = ins.file;
                h.line = ins.line;
                h.col = ins.col;
                out_.hints.push_back(std::move(h));
            }
            CodeHint& h = out_.hints[it->second];
            h.pcs.push_back(int32_t(base_ + int(k)));
            // The subject: the built-ins called, else the line's last expression.
            std::string what = callee ? callee->name : Subject(b_, SingleDest(b_.prog, ins));
            if (callee) {
                if (("," + h.subject + ",").find("," + what + ",") == std::string::npos)
                    h.subject += (h.subject.empty() ? "" : ",") + what;
            } else if (!what.empty()) {
                h.subject = what;
            }
        }
    }

    const ProgramBuilder& b_;
    Program& out_;
    const Segment& seg_;
    int base_;
};

} // namespace

void FindHintSites(const ProgramBuilder& b, Program& out) {
    if (b.segments.empty() || out.code.size() - size_t(out.bodyBegin) != b.segments.back().size()) return;
    SiteFinder(b, out).Run();
}

} // namespace slvm::compiler

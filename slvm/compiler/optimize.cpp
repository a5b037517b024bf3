#include "slvm/compiler/optimize.h"

#include "slvm/compiler/constfold.h"
#include "slvm/compiler/storage.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

namespace slvm::compiler {

namespace {

using Segment = std::vector<Instruction>;

bool IsOpener(Opcode op) {
    return op == Opcode::if_ || op == Opcode::loop_ || op == Opcode::fnbegin_ || op == Opcode::illuminance_ ||
           op == Opcode::illuminate_ || op == Opcode::solar_;
}
bool IsCloser(Opcode op) {
    return op == Opcode::endif_ || op == Opcode::endloop_ || op == Opcode::fnend_ ||
           op == Opcode::endilluminance_ || op == Opcode::endilluminate_ || op == Opcode::endsolar_;
}

// For each opener, the index of its closer (and else for if); -1 elsewhere.
struct Matches {
    std::vector<int> close;  // opener -> closer
    std::vector<int> middle; // if -> else (or -1); loop -> looptest (or -1)
    std::vector<int> parent; // instruction -> innermost enclosing opener (or -1)
};

Matches Match(const Segment& seg) {
    Matches m;
    m.close.assign(seg.size(), -1);
    m.middle.assign(seg.size(), -1);
    m.parent.assign(seg.size(), -1);
    std::vector<int> stack;
    for (int i = 0; i < int(seg.size()); ++i) {
        Opcode op = seg[size_t(i)].op;
        if (IsCloser(op)) {
            if (!stack.empty()) {
                m.close[size_t(stack.back())] = i;
                stack.pop_back();
            }
        }
        m.parent[size_t(i)] = stack.empty() ? -1 : stack.back();
        if ((op == Opcode::else_ || op == Opcode::looptest_) && !stack.empty() && m.middle[size_t(stack.back())] < 0)
            m.middle[size_t(stack.back())] = i;
        if (IsOpener(op)) stack.push_back(i);
    }
    return m;
}

} // namespace

bool IsControl(Opcode op) {
    return IsOpener(op) || IsCloser(op) || op == Opcode::else_ || op == Opcode::looptest_ ||
           op == Opcode::loopnext_ || op == Opcode::break_ || op == Opcode::continue_ || op == Opcode::fnreturn_;
}

bool PureComputation(const Program& prog, const Instruction& ins) {
    switch (ins.op) {
    case Opcode::promote_: case Opcode::neg_: case Opcode::add_: case Opcode::sub_: case Opcode::mul_:
    case Opcode::div_: case Opcode::dot_: case Opcode::cross_: case Opcode::eq_: case Opcode::ne_:
    case Opcode::lt_: case Opcode::le_: case Opcode::gt_: case Opcode::ge_: case Opcode::and_:
    case Opcode::or_: case Opcode::not_: case Opcode::triple_: case Opcode::matrix16_:
    case Opcode::fromspace_: case Opcode::aref_:
        return true;
    case Opcode::call_: {
        const BuiltinRef& b = prog.builtins[size_t(ins.args[0])];
        if (b.name == "printf" || b.flags.find('L') != std::string::npos) return false;
        for (size_t i = 0; i + 2 < ins.args.size(); ++i)
            if (BuiltinArgIsOutput(b, i)) return false;
        return ins.args[1] >= 0;
    }
    default: return false;
    }
}

int SingleDest(const Program& prog, const Instruction& ins) {
    int dest = -1, count = 0;
    ForEachRegister(prog, ins, [&](int r, bool w) {
        if (w) {
            dest = r;
            ++count;
        }
    });
    return count == 1 ? dest : -1;
}

namespace {

bool Reads(const Program& prog, const Instruction& ins, int reg) {
    bool found = false;
    ForEachRegister(prog, ins, [&](int r, bool w) { found |= !w && r == reg; });
    return found;
}

// Replaces register from with to in the read operands of ins.
void ReplaceReads(const Program& prog, Instruction& ins, int from, int to) {
    std::string_view sig = GetOpcodeInfo(ins.op).operands;
    const BuiltinRef* b = nullptr;
    size_t argIndex = 0;
    for (size_t i = 0; i < ins.args.size(); ++i) {
        char k = OperandKind(sig, i);
        if (k == 'b') b = &prog.builtins[size_t(ins.args[i])];
        bool read = k == 's' || k == 'o' || k == 'c';
        if (k == 'a') {
            read = !(b && BuiltinArgIsOutput(*b, argIndex));
            ++argIndex;
        }
        if (read && ins.args[i] == from) ins.args[i] = to;
    }
}

class Optimizer {
public:
    Optimizer(ProgramBuilder& b, const OptimizeOptions& o) : b_(b), opt_(o) {}

    void Run() {
        for (int iter = 0; iter < 20; ++iter) {
            bool changed = false;
            if (opt_.fold) {
                changed |= FoldConstants();
                changed |= PropagateConstants();
                changed |= FoldConditions();
            }
            if (opt_.dce) {
                changed |= Coalesce();
                changed |= RemoveDeadCode();
                changed |= RemoveEmptyStructures();
            }
            if (!changed) break;
        }
        if (opt_.hoist)
            for (int iter = 0; iter < 20 && Hoist(); ++iter) {
            }
    }

private:
    Program& P() { return b_.prog; }
    bool IsConst(int r) const { return b_.prog.registers[size_t(r)].kind == RegisterKind::Constant; }

    int NewConst(Type t, const Value& v) {
        for (size_t r = 0; r < b_.prog.registers.size(); ++r) {
            const Register& reg = b_.prog.registers[r];
            if (reg.kind == RegisterKind::Constant && reg.type == t && reg.value == v) return int(r);
        }
        Register reg;
        reg.type = t;
        reg.kind = RegisterKind::Constant;
        reg.value = v;
        b_.prog.registers.push_back(reg);
        RegInfo info;
        info.declared = StorageSpec::Uniform;
        b_.info.push_back(info);
        return int(b_.prog.registers.size() - 1);
    }

    bool FoldConstants() {
        bool changed = false;
        for (auto& seg : b_.segments)
            for (auto& ins : seg) {
                if (ins.op == Opcode::mov_ || IsControl(ins.op)) continue;
                int dest = SingleDest(P(), ins);
                if (dest < 0) continue;
                auto v = FoldInstruction(P(), ins);
                if (!v) continue;
                Type t = P().registers[size_t(dest)].type;
                int c = NewConst(t, *v);
                ins.op = Opcode::mov_;
                ins.args = {dest, c};
                changed = true;
            }
        return changed;
    }

    // Registers written exactly once, by "mov r const" outside any structure,
    // are replaced by the constant.
    bool PropagateConstants() {
        size_t n = P().registers.size();
        std::vector<int> writes(n, 0);
        for (auto& seg : b_.segments)
            for (auto& ins : seg) ForEachRegister(P(), ins, [&](int r, bool w) { writes[size_t(r)] += w; });
        bool changed = false;
        for (auto& seg : b_.segments) {
            int depth = 0;
            for (size_t i = 0; i < seg.size(); ++i) {
                Instruction& ins = seg[i];
                if (IsOpener(ins.op)) ++depth;
                if (IsCloser(ins.op)) --depth;
                if (ins.op != Opcode::mov_) continue;
                int d = ins.args[0], c = ins.args[1];
                // Inside structures only single-assignment temporaries qualify.
                if (depth != 0 && !b_.info[size_t(d)].isTemp) continue;
                if (!IsConst(c) || writes[size_t(d)] != 1) continue;
                RegisterKind k = P().registers[size_t(d)].kind;
                if (k != RegisterKind::Local && k != RegisterKind::Temporary) continue;
                if (!(P().registers[size_t(d)].type == P().registers[size_t(c)].type)) continue;
                bool used = false;
                for (auto& s2 : b_.segments)
                    for (auto& other : s2)
                        if (Reads(P(), other, d)) {
                            ReplaceReads(P(), other, d, c);
                            used = true;
                        }
                changed |= used;
            }
        }
        return changed;
    }

    // if/looptest on constant conditions.
    bool FoldConditions() {
        bool changed = false;
        for (auto& seg : b_.segments) {
            Matches m = Match(seg);
            for (size_t i = 0; i < seg.size(); ++i) {
                Instruction& ins = seg[i];
                if (ins.op == Opcode::if_ && IsConst(ins.args[0])) {
                    bool cond = P().registers[size_t(ins.args[0])].value.floats.at(0) != 0;
                    int close = m.close[i], mid = m.middle[i];
                    if (close < 0) continue;
                    Segment out(seg.begin(), seg.begin() + long(i));
                    if (cond) out.insert(out.end(), seg.begin() + long(i) + 1, seg.begin() + (mid >= 0 ? mid : close));
                    else if (mid >= 0) out.insert(out.end(), seg.begin() + mid + 1, seg.begin() + close);
                    out.insert(out.end(), seg.begin() + close + 1, seg.end());
                    seg = std::move(out);
                    changed = true;
                    break; // indices changed: next round
                }
                if (ins.op == Opcode::looptest_ && IsConst(ins.args[0])) {
                    bool cond = P().registers[size_t(ins.args[0])].value.floats.at(0) != 0;
                    int loop = m.parent[i];
                    if (loop < 0 || seg[size_t(loop)].op != Opcode::loop_) continue;
                    if (cond) {
                        seg.erase(seg.begin() + long(i));
                    } else {
                        int close = m.close[size_t(loop)];
                        if (close < 0) continue;
                        // The condition code runs once, then the loop is over.
                        Segment out(seg.begin(), seg.begin() + loop);
                        out.insert(out.end(), seg.begin() + loop + 1, seg.begin() + long(i));
                        out.insert(out.end(), seg.begin() + close + 1, seg.end());
                        seg = std::move(out);
                    }
                    changed = true;
                    break;
                }
            }
        }
        return changed;
    }

    // "op t, ...; mov x, t" with t a one-use temporary becomes "op x, ...".
    bool Coalesce() {
        size_t n = P().registers.size();
        std::vector<int> reads(n, 0), writes(n, 0);
        for (auto& seg : b_.segments)
            for (auto& ins : seg)
                ForEachRegister(P(), ins, [&](int r, bool w) { (w ? writes : reads)[size_t(r)]++; });
        bool changed = false;
        for (auto& seg : b_.segments) {
            for (size_t i = 0; i + 1 < seg.size(); ++i) {
                Instruction& a = seg[i];
                Instruction& m = seg[i + 1];
                if (m.op != Opcode::mov_ || IsControl(a.op) || a.op == Opcode::aset_) continue;
                int t = m.args[1], x = m.args[0];
                if (SingleDest(P(), a) != t || !b_.info[size_t(t)].isTemp) continue;
                if (reads[size_t(t)] != 1 || writes[size_t(t)] != 1) continue;
                const Register& rt = P().registers[size_t(t)];
                const Register& rx = P().registers[size_t(x)];
                if (!(rt.type == rx.type) || (rt.varying && !rx.varying)) continue;
                // Only componentwise operations may read their destination.
                bool componentwise = (a.op == Opcode::add_ || a.op == Opcode::sub_ || a.op == Opcode::mul_ ||
                                      a.op == Opcode::div_ || a.op == Opcode::neg_) &&
                                     !rx.type.Is(BaseType::Matrix) && !rx.type.IsArray();
                if (!componentwise && Reads(P(), a, x)) continue;
                std::string_view sig = GetOpcodeInfo(a.op).operands;
                for (size_t k = 0; k < a.args.size(); ++k) {
                    char kind = OperandKind(sig, k);
                    if ((kind == 'd' || kind == 'D') && a.args[k] == t) a.args[k] = x;
                }
                seg.erase(seg.begin() + long(i) + 1);
                changed = true;
            }
        }
        return changed;
    }

    bool HasSideEffect(const Instruction& ins) const {
        if (IsControl(ins.op)) return true;
        if (ins.op == Opcode::call_) {
            const BuiltinRef& b = b_.prog.builtins[size_t(ins.args[0])];
            // printf prints; a renderer service this renderer lacks warns
            // (and slc --info lists it), so neither is dead when unused.
            if (b.name == "printf" || b.flags.find('R') != std::string::npos) return true;
        }
        bool root = false;
        ForEachRegister(b_.prog, ins, [&](int r, bool w) {
            if (!w) return;
            RegisterKind k = b_.prog.registers[size_t(r)].kind;
            root |= k == RegisterKind::Global || k == RegisterKind::Parameter;
        });
        return root;
    }

    bool RemoveDeadCode() {
        size_t n = P().registers.size();
        std::vector<char> needed(n, 0);
        std::vector<std::vector<char>> live;
        for (auto& seg : b_.segments) {
            live.emplace_back(seg.size(), 0);
            for (size_t i = 0; i < seg.size(); ++i) live.back()[i] = HasSideEffect(seg[i]);
        }
        bool grew = true;
        while (grew) {
            grew = false;
            for (size_t s = 0; s < b_.segments.size(); ++s)
                for (size_t i = 0; i < b_.segments[s].size(); ++i) {
                    const Instruction& ins = b_.segments[s][i];
                    if (!live[s][i]) {
                        bool writesNeeded = false;
                        ForEachRegister(P(), ins, [&](int r, bool w) { writesNeeded |= w && needed[size_t(r)]; });
                        if (!writesNeeded) continue;
                        live[s][i] = 1;
                        grew = true;
                    }
                    ForEachRegister(P(), ins, [&](int r, bool w) {
                        if (!w && !needed[size_t(r)]) {
                            needed[size_t(r)] = 1;
                            grew = true;
                        }
                    });
                }
        }
        bool changed = false;
        for (size_t s = 0; s < b_.segments.size(); ++s) {
            Segment out;
            for (size_t i = 0; i < b_.segments[s].size(); ++i)
                if (live[s][i]) out.push_back(std::move(b_.segments[s][i]));
                else changed = true;
            b_.segments[s] = std::move(out);
        }
        return changed;
    }

    bool RemoveEmptyStructures() {
        bool changed = false;
        for (auto& seg : b_.segments) {
            for (size_t i = 0; i + 1 < seg.size(); ++i) {
                Opcode a = seg[i].op, b = seg[i + 1].op;
                bool pair = (a == Opcode::if_ && b == Opcode::endif_) || (a == Opcode::fnbegin_ && b == Opcode::fnend_) ||
                            (a == Opcode::else_ && b == Opcode::endif_);
                if (pair) {
                    if (a == Opcode::else_) seg.erase(seg.begin() + long(i));
                    else seg.erase(seg.begin() + long(i), seg.begin() + long(i) + 2);
                    changed = true;
                    i = i > 0 ? i - 1 : 0;
                    if (seg.size() < 2) break;
                }
                if (i + 2 < seg.size() && a == Opcode::if_ && b == Opcode::else_ && seg[i + 2].op == Opcode::endif_) {
                    seg.erase(seg.begin() + long(i), seg.begin() + long(i) + 3);
                    changed = true;
                }
            }
        }
        return changed;
    }

    bool Hoistable(const Instruction& ins) const { return PureComputation(b_.prog, ins); }

    // Whether a region (opener index) runs under a varying condition.
    bool VaryingRegion(const Segment& seg, const Matches& m, int opener) const {
        const Instruction& ins = seg[size_t(opener)];
        switch (ins.op) {
        case Opcode::if_: return b_.prog.registers[size_t(ins.args[0])].varying;
        case Opcode::loop_: {
            int test = m.middle[size_t(opener)];
            if (test >= 0 && seg[size_t(test)].op == Opcode::looptest_)
                return b_.prog.registers[size_t(seg[size_t(test)].args[0])].varying;
            return false;
        }
        case Opcode::illuminance_: case Opcode::illuminate_: case Opcode::solar_: return true;
        default: return false;
        }
    }

    // Moves uniform, pure computations one region outwards when their
    // region is varying and their sources are not written inside it.
    bool Hoist() {
        bool changed = false;
        for (auto& seg : b_.segments) {
            Matches m = Match(seg);
            std::vector<int> target(seg.size(), -1);
            bool any = false;
            for (size_t i = 0; i < seg.size(); ++i) {
                const Instruction& ins = seg[i];
                int region = m.parent[i];
                if (region < 0 || !Hoistable(ins) || !VaryingRegion(seg, m, region)) continue;
                int dest = SingleDest(P(), ins);
                if (dest < 0 || !b_.info[size_t(dest)].isTemp || P().registers[size_t(dest)].varying) continue;
                int close = m.close[size_t(region)];
                if (close < 0) continue;
                bool ok = true;
                ForEachRegister(P(), ins, [&](int r, bool w) {
                    if (w || !ok) return;
                    if (P().registers[size_t(r)].varying) ok = false;
                });
                if (!ok) continue;
                // No source may be written inside the region (except by
                // instructions hoisted in this same pass, which stay before i).
                for (int k = region; k <= close && ok; ++k) {
                    if (size_t(k) == i) continue;
                    if (target[size_t(k)] == region) continue;
                    ForEachRegister(P(), seg[size_t(k)], [&](int r, bool w) {
                        if (w && Reads(P(), ins, r)) ok = false;
                    });
                }
                if (!ok) continue;
                target[i] = region;
                any = true;
            }
            if (!any) continue;
            Segment out;
            out.reserve(seg.size());
            for (size_t i = 0; i < seg.size(); ++i) {
                for (size_t k = i; k < seg.size(); ++k)
                    if (target[k] == int(i)) out.push_back(seg[k]);
                if (target[i] < 0) out.push_back(std::move(seg[i]));
            }
            seg = std::move(out);
            changed = true;
        }
        return changed;
    }

    ProgramBuilder& b_;
    OptimizeOptions opt_;
};

} // namespace

void Optimize(ProgramBuilder& b, const OptimizeOptions& options) {
    b.origin.clear();
    b.chain.clear();
    Optimizer(b, options).Run();
}

namespace {

// The value a parameter's default code stores when it only moves a
// constant into it or sets every element of an array to constants.
std::optional<Value> ConstantDefault(const Program& prog, const std::vector<Instruction>& seg, int reg) {
    const Register& target = prog.registers[size_t(reg)];
    auto isConst = [&](int r) { return r >= 0 && prog.registers[size_t(r)].kind == RegisterKind::Constant; };
    if (seg.size() == 1 && seg[0].op == Opcode::mov_ && seg[0].args[0] == reg && isConst(seg[0].args[1]) &&
        prog.registers[size_t(seg[0].args[1])].type == target.type)
        return prog.registers[size_t(seg[0].args[1])].value;
    int len = target.type.arrayLen;
    if (len <= 0 || seg.size() != size_t(len)) return std::nullopt;
    bool isString = target.type.base == BaseType::String;
    size_t comps = size_t(target.type.Components());
    Value v;
    if (isString) v.strings.resize(size_t(len));
    else v.floats.resize(size_t(len) * comps);
    std::vector<char> set(size_t(len), 0);
    for (const Instruction& ins : seg) {
        if (ins.op != Opcode::aset_ || ins.args[0] != reg || !isConst(ins.args[1]) || !isConst(ins.args[2]))
            return std::nullopt;
        const Value& idx = prog.registers[size_t(ins.args[1])].value;
        const Register& elem = prog.registers[size_t(ins.args[2])];
        if (idx.floats.size() != 1 || elem.type != Type(target.type.base)) return std::nullopt;
        float fi = idx.floats[0];
        if (!(fi >= 0 && fi < float(len)) || fi != std::trunc(fi)) return std::nullopt;
        size_t i = size_t(fi);
        set[i] = 1;
        if (isString) {
            if (elem.value.strings.size() != 1) return std::nullopt;
            v.strings[i] = elem.value.strings[0];
        } else {
            if (elem.value.floats.size() != comps) return std::nullopt;
            std::copy(elem.value.floats.begin(), elem.value.floats.end(), v.floats.begin() + long(i * comps));
        }
    }
    if (std::find(set.begin(), set.end(), 0) != set.end()) return std::nullopt;
    return v;
}

} // namespace

Program Finalize(ProgramBuilder& b, const std::vector<std::string>& files) {
    Program& src = b.prog;
    // Constant parameter defaults become the parameter's value.
    for (size_t p = 0; p < src.parameters.size() && p < b.segments.size(); ++p) {
        auto& seg = b.segments[p];
        int reg = src.parameters[p].reg;
        if (auto v = ConstantDefault(src, seg, reg)) {
            src.registers[size_t(reg)].value = std::move(*v);
            seg.clear();
        }
    }
    // Keep only registers something refers to.
    size_t n = src.registers.size();
    std::vector<char> used(n, 0);
    for (auto& p : src.parameters) used[size_t(p.reg)] = 1;
    for (auto& seg : b.segments)
        for (auto& ins : seg) ForEachRegister(src, ins, [&](int r, bool) { used[size_t(r)] = 1; });
    std::vector<int> remap(n, -1);
    Program out;
    out.type = src.type;
    out.name = src.name;
    out.files = files;
    out.builtins = src.builtins;
    for (size_t r = 0; r < n; ++r)
        if (used[r]) {
            remap[r] = int(out.registers.size());
            out.registers.push_back(src.registers[r]);
        }
    auto mapIns = [&](Instruction ins) {
        std::string_view sig = GetOpcodeInfo(ins.op).operands;
        for (size_t i = 0; i < ins.args.size(); ++i) {
            char k = OperandKind(sig, i);
            if (k == 'i' || k == 'b') continue;
            if (ins.args[i] >= 0) ins.args[i] = remap[size_t(ins.args[i])];
        }
        return ins;
    };
    for (size_t p = 0; p < src.parameters.size(); ++p) {
        Parameter param;
        param.reg = remap[size_t(src.parameters[p].reg)];
        param.source = src.parameters[p].source;
        param.initBegin = int32_t(out.code.size());
        if (p < b.segments.size())
            for (auto& ins : b.segments[p]) out.code.push_back(mapIns(ins));
        param.initEnd = int32_t(out.code.size());
        out.parameters.push_back(param);
    }
    out.bodyBegin = int32_t(out.code.size());
    if (b.segments.size() > src.parameters.size())
        for (auto& ins : b.segments.back()) out.code.push_back(mapIns(ins));
    // Drop builtins no longer called, renumbering the calls.
    std::vector<int> builtinMap(out.builtins.size(), -1);
    std::vector<BuiltinRef> builtins;
    for (auto& ins : out.code)
        if (ins.op == Opcode::call_) {
            int& bi = builtinMap[size_t(ins.args[0])];
            if (bi < 0) {
                bi = int(builtins.size());
                builtins.push_back(out.builtins[size_t(ins.args[0])]);
            }
            ins.args[0] = bi;
        }
    out.builtins = std::move(builtins);
    std::set<std::string> read, written;
    for (auto& ins : out.code) {
        ForEachRegister(out, ins, [&](int r, bool w) {
            const Register& reg = out.registers[size_t(r)];
            if (reg.kind != RegisterKind::Global) return;
            (w ? written : read).insert(reg.name);
        });
        if (ins.op == Opcode::call_ && out.builtins[size_t(ins.args[0])].flags.find('D') != std::string::npos)
            out.needsDerivatives = true;
        if (ins.op == Opcode::call_) {
            const BuiltinRef& bi = out.builtins[size_t(ins.args[0])];
            // Implicit global reads of some built-ins.
            if (bi.name == "texture" && bi.args == "s ...") read.insert({"s", "t"});
            if (bi.name == "faceforward" && bi.args == "P v") read.insert("Ng");
            if (bi.name == "diffuse" || bi.name == "specular" || bi.name == "phong" || bi.name == "ambient")
                read.insert("P");
        }
        if (ins.op == Opcode::illuminate_ || ins.op == Opcode::solar_) written.insert("L");
    }
    out.globalsRead.assign(read.begin(), read.end());
    out.globalsWritten.assign(written.begin(), written.end());
    out.Link();
    return out;
}

} // namespace slvm::compiler

#include "slvm/compiler/storage.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <set>
#include <tuple>

namespace slvm::compiler {

namespace {

// An open structure: cond says a varying condition selects the points
// inside; exit says some points left early (varying break/continue/return).
struct Context {
    Opcode op;
    size_t index;
    bool cond;
    bool exit;
};

std::string Describe(const Register& r) {
    switch (r.kind) {
    case RegisterKind::Parameter: return "uniform parameter '" + r.name + "'";
    case RegisterKind::Global: return "uniform global '" + r.name + "'";
    default: return "uniform variable '" + r.name + "'";
    }
}

// The SL text of the expression a temporary holds, or "".
std::string ExprText(const ProgramBuilder& b, size_t r) {
    const RegInfo& info = b.info[r];
    return b.prog.registers[r].kind == RegisterKind::Temporary && info.expr ? SourceText(*info.expr) : "";
}

// A varying value reaches uniform register r.
std::string VaryingValueMessage(const ProgramBuilder& b, size_t r) {
    const RegInfo& info = b.info[r];
    if (!info.passedTo.empty()) return "cannot pass a varying argument to " + info.passedTo;
    std::string text = ExprText(b, r);
    if (!text.empty() && b.prog.registers[r].type.base == BaseType::String)
        return "'" + text + "' is a varying string: strings are uniform only";
    if (!text.empty()) return "'" + text + "' must be uniform here but is varying";
    return "cannot assign a varying value to " + Describe(b.prog.registers[r]);
}

// Where to report a problem with instruction i of segment si: code
// expanded from a function of the shader's own file is reported at the call
// in the shader; code from a function in a header where it is, followed by
// the chain of calls that reached it.
SourceLoc Origin(const ProgramBuilder& b, size_t si, size_t i, std::string* note = nullptr) {
    const Instruction& ins = b.segments[si][i];
    SourceLoc own{ins.file, ins.line, ins.col};
    if (si >= b.origin.size() || i >= b.origin[si].size()) return own;
    int chain = si < b.chain.size() && i < b.chain[si].size() ? b.chain[si][i] : -1;
    if (ins.file != b.mainFile && chain >= 0) {
        if (note) *note = b.chains[size_t(chain)];
        return own;
    }
    return b.origin[si][i];
}

void Report(Diagnostics& diags, const ProgramBuilder& b, size_t si, size_t i, std::string message) {
    std::string note;
    SourceLoc loc = Origin(b, si, i, &note);
    diags.Error(loc, std::move(message), std::move(note));
}

// Uniform variables assigned under a varying condition hold, after that
// condition's region, a value that depends on which points took the branch
// (or left the loop when): reading them there is an error, reported at the
// assignment. Inside the region the value is the same on every active
// point (a loop counter), so it compiles. A forward data flow over the
// structured code of each segment: per register, the assignments whose
// region it may still carry; loops and illuminance run to a fixed point
// over their back edges.
void CheckUniformLeaks(const ProgramBuilder& b, const std::vector<char>& varying,
                       const std::vector<std::vector<char>>& loopVarying, Diagnostics& diags) {
    constexpr size_t kStale = size_t(-1); // the region was left (or entered again)
    struct Dirty {
        size_t region; ///< index of the region's opening instruction, or kStale
        size_t write;  ///< index of the assignment
        bool operator==(const Dirty&) const = default;
        bool operator<(const Dirty& o) const { return std::tie(region, write) < std::tie(o.region, o.write); }
    };
    struct State {
        bool dead = false;
        std::map<int, std::vector<Dirty>> regs; // sorted, unique
        bool operator==(const State&) const = default;
    };
    auto merge = [](State a, const State& o) {
        if (o.dead) return a;
        if (a.dead) return o;
        for (const auto& [r, list] : o.regs) {
            auto& mine = a.regs[r];
            std::vector<Dirty> out;
            std::set_union(mine.begin(), mine.end(), list.begin(), list.end(), std::back_inserter(out));
            mine = std::move(out);
        }
        return a;
    };
    auto stale = [&](State st, size_t region) {
        for (auto& [r, list] : st.regs) {
            for (Dirty& d : list)
                if (d.region == region) d.region = kStale;
            std::sort(list.begin(), list.end());
            list.erase(std::unique(list.begin(), list.end()), list.end());
        }
        return st;
    };
    const auto& regs = b.prog.registers;
    auto tracked = [&](int r) {
        const Register& reg = regs[size_t(r)];
        return !varying[size_t(r)] && reg.kind != RegisterKind::Constant && reg.kind != RegisterKind::Global &&
               !b.info[size_t(r)].isTemp;
    };
    for (size_t si = 0; si < b.segments.size(); ++si) {
        const auto& seg = b.segments[si];
        std::set<std::pair<size_t, int>> reported;
        struct Frame {
            Opcode op;
            size_t index;
            bool varyingRegion;
            State entry, other, exits; // if: the entry (then: else state); loops: the exits
            bool hasElse = false;
        };
        std::map<size_t, State> backEdge; // loop/illuminance index -> state at its end, all passes
        // at: the reading instruction, or seg.size() for the renderer reading an output parameter.
        auto readCheck = [&](const State& st, const std::vector<Frame>& frames, int r, bool report, size_t at) {
            auto it = st.regs.find(r);
            if (it == st.regs.end()) return;
            for (const Dirty& d : it->second) {
                bool inside = false;
                for (const Frame& f : frames) inside |= f.varyingRegion && f.index == d.region;
                if (inside || !report || !reported.insert({d.write, r}).second) continue;
                const Register& reg = regs[size_t(r)];
                std::string text = ExprText(b, size_t(r));
                bool str = reg.type.base == BaseType::String;
                std::string msg;
                if (!text.empty())
                    msg = "'" + text + (str ? "' chooses a string under a varying condition: strings are uniform only"
                                            : "' must be uniform here but depends on a varying condition");
                else if (str)
                    msg = "string variable '" + reg.name +
                          "' is chosen under a varying condition and read after it: strings are uniform only";
                else
                    msg = Describe(reg) + " is assigned under a varying condition and read after it, where its "
                                          "value depends on which points ran that code (declare it varying)";
                if (at < seg.size()) {
                    SourceLoc where = Origin(b, si, at);
                    msg += "; read at " + diags.FileName(where.file) + ":" + std::to_string(where.line);
                } else {
                    msg += "; an output parameter, read by the renderer after the shader";
                }
                Report(diags, b, si, d.write, msg);
            }
        };
        for (int passNo = 0; passNo < 8; ++passNo) {
            State st;
            std::vector<Frame> frames;
            std::map<size_t, State> newBackEdge = backEdge;
            auto innermostRegion = [&]() -> size_t {
                for (size_t k = frames.size(); k-- > 0;)
                    if (frames[k].varyingRegion) return frames[k].index;
                return kStale;
            };
            auto enclosingLoop = [&](int depth) -> Frame* {
                for (size_t k = frames.size(); k-- > 0;) {
                    if (frames[k].op == Opcode::fnbegin_) return nullptr;
                    if (frames[k].op == Opcode::loop_ && --depth == 0) return &frames[k];
                }
                return nullptr;
            };
            for (size_t i = 0; i < seg.size(); ++i) {
                const Instruction& ins = seg[i];
                switch (ins.op) {
                case Opcode::if_:
                    readCheck(st, frames, ins.args[0], passNo == 7, i);
                    frames.push_back({ins.op, i, varying[size_t(ins.args[0])] != 0, {}, {}, {}});
                    frames.back().entry = stale(st, i);
                    st = frames.back().entry;
                    continue;
                case Opcode::else_:
                    if (frames.empty()) continue;
                    frames.back().other = st;
                    frames.back().hasElse = true;
                    st = frames.back().entry;
                    continue;
                case Opcode::endif_: {
                    if (frames.empty()) continue;
                    Frame f = std::move(frames.back());
                    frames.pop_back();
                    st = merge(st, f.hasElse ? f.other : f.entry);
                    continue;
                }
                case Opcode::loop_:
                case Opcode::illuminance_:
                case Opcode::illuminate_:
                case Opcode::solar_: {
                    if (ins.op != Opcode::loop_)
                        ForEachRegister(b.prog, ins, [&](int r, bool w) {
                            if (!w) readCheck(st, frames, r, passNo == 7, i);
                        });
                    bool region = ins.op == Opcode::loop_ ? loopVarying[si][i] != 0 : true;
                    Frame f{ins.op, i, region, {}, {}, {}};
                    f.entry = stale(st, i);
                    f.exits.dead = true;
                    if (ins.op == Opcode::illuminance_ || ins.op == Opcode::illuminate_ || ins.op == Opcode::solar_)
                        f.exits = f.entry; // the body may run for no light
                    st = f.entry;
                    if (ins.op == Opcode::loop_ || ins.op == Opcode::illuminance_) {
                        auto it = backEdge.find(i);
                        if (it != backEdge.end()) st = merge(st, it->second);
                    }
                    frames.push_back(std::move(f));
                    continue;
                }
                case Opcode::looptest_:
                    readCheck(st, frames, ins.args[0], passNo == 7, i);
                    if (Frame* f = enclosingLoop(1)) f->exits = merge(f->exits, st);
                    continue;
                case Opcode::loopnext_: {
                    if (Frame* f = enclosingLoop(1)) st = merge(st, f->other); // continues
                    continue;
                }
                case Opcode::break_:
                    if (Frame* f = enclosingLoop(ins.args[0])) f->exits = merge(f->exits, st);
                    st = State{};
                    st.dead = true;
                    continue;
                case Opcode::continue_:
                    if (Frame* f = enclosingLoop(ins.args[0])) f->other = merge(f->other, st);
                    st = State{};
                    st.dead = true;
                    continue;
                case Opcode::fnbegin_:
                    frames.push_back({ins.op, i, false, {}, {}, {}});
                    frames.back().exits.dead = true;
                    continue;
                case Opcode::fnreturn_:
                    for (size_t k = frames.size(); k-- > 0;)
                        if (frames[k].op == Opcode::fnbegin_) {
                            frames[k].exits = merge(frames[k].exits, st);
                            break;
                        }
                    st = State{};
                    st.dead = true;
                    continue;
                case Opcode::fnend_:
                case Opcode::endloop_:
                case Opcode::endilluminance_:
                case Opcode::endilluminate_:
                case Opcode::endsolar_: {
                    if (frames.empty()) continue;
                    Frame f = std::move(frames.back());
                    frames.pop_back();
                    if (ins.op == Opcode::endloop_ || ins.op == Opcode::endilluminance_) {
                        // Back to the top: the end of the body and the continues.
                        State& be = newBackEdge[f.index];
                        be = merge(merge(be, st), f.other);
                        // A loop is left at its test or by a break; illuminance after any light.
                        st = ins.op == Opcode::endloop_ ? f.exits : merge(f.exits, st);
                    } else {
                        st = merge(f.exits, st);
                    }
                    continue;
                }
                default: break;
                }
                if (st.dead) continue;
                // Reads first (an instruction reads its sources before it writes).
                ForEachRegister(b.prog, ins, [&](int r, bool w) {
                    if (!w) readCheck(st, frames, r, passNo == 7, i);
                });
                bool partial = ins.op == Opcode::aset_ || ins.op == Opcode::call_;
                size_t region = innermostRegion();
                ForEachRegister(b.prog, ins, [&](int r, bool w) {
                    if (!w || !tracked(r)) return;
                    if (region == kStale) {
                        // Assigned for every point: what it held before is gone.
                        if (!partial) st.regs.erase(r);
                        return;
                    }
                    auto& list = st.regs[r];
                    if (!partial) list.clear();
                    Dirty d{region, i};
                    if (std::find(list.begin(), list.end(), d) == list.end()) {
                        list.push_back(d);
                        std::sort(list.begin(), list.end());
                    }
                });
            }
            // Output parameters are read by the renderer after the shader.
            if (si + 1 == b.segments.size())
                for (size_t r = 0; r < regs.size(); ++r)
                    if (regs[r].kind == RegisterKind::Parameter && regs[r].output)
                        readCheck(st, frames, int(r), passNo == 7, seg.size());
            if (passNo == 7) break;
            if (newBackEdge == backEdge) passNo = 6; // converged: one more pass reports
            backEdge = std::move(newBackEdge);
        }
    }
}

} // namespace

bool GlobalWritableIn(ShaderType t, const std::string& name) {
    switch (t) {
    case ShaderType::Surface: return name == "Ci" || name == "Oi" || name == "P" || name == "N";
    case ShaderType::Displacement: return name == "P" || name == "N";
    case ShaderType::Light: return name == "Cl" || name == "Ol" || name == "L";
    case ShaderType::Volume: return name == "Ci" || name == "Oi";
    case ShaderType::Imager: return name == "Ci" || name == "Oi" || name == "alpha";
    }
    return false;
}

namespace {

// Globals each shader type has (RISpec 3.2, the shader-type tables).
bool GlobalAvailable(ShaderType t, const std::string& n) {
    auto in = [&](std::initializer_list<const char*> names) {
        for (const char* x : names)
            if (n == x) return true;
        return false;
    };
    switch (t) {
    case ShaderType::Surface:
        return in({"Cs", "Os", "P", "dPdu", "dPdv", "N", "Ng", "u", "v", "du", "dv", "s", "t", "L", "Cl", "Ol", "E",
                   "I", "ncomps", "time", "dtime", "dPdtime", "Ci", "Oi"});
    case ShaderType::Light:
        return in({"P", "dPdu", "dPdv", "N", "Ng", "u", "v", "du", "dv", "s", "t", "L", "Ps", "E", "ncomps", "time",
                   "dtime", "Cl", "Ol"});
    case ShaderType::Displacement:
        return in({"P", "dPdu", "dPdv", "N", "Ng", "I", "E", "u", "v", "du", "dv", "s", "t", "ncomps", "time",
                   "dtime", "dPdtime"});
    case ShaderType::Volume:
        return in({"P", "E", "I", "Ci", "Oi", "L", "Cl", "ncomps", "time", "dtime"});
    case ShaderType::Imager: return in({"P", "Ci", "Oi", "alpha", "ncomps", "time", "dtime"});
    }
    return false;
}

} // namespace

void CheckGlobalWrites(const ProgramBuilder& b, Diagnostics& diags) {
    for (size_t si = 0; si < b.segments.size(); ++si)
        for (size_t i = 0; i < b.segments[si].size(); ++i) {
            const Instruction& ins = b.segments[si][i];
            ForEachRegister(b.prog, ins, [&](int r, bool w) {
                const Register& reg = b.prog.registers[size_t(r)];
                if (reg.kind != RegisterKind::Global) return;
                if (!GlobalAvailable(b.prog.type, reg.name)) {
                    Report(diags, b, si, i, "'" + reg.name + "' is not available in " +
                                                std::string(ShaderTypeName(b.prog.type)) + " shaders");
                    return;
                }
                if (!w || GlobalWritableIn(b.prog.type, reg.name)) return;
                // Writes in the shader body, and writes of globals no shader
                // may write, were reported by the type checker.
                bool expanded = si < b.chain.size() && i < b.chain[si].size() && b.chain[si][i] >= 0;
                static const char* const writable[] = {"Ci", "Oi", "P", "N", "Cl", "Ol", "L", "alpha"};
                bool anywhere = false;
                for (const char* n : writable) anywhere |= reg.name == n;
                if (!expanded || !anywhere) return;
                Report(diags, b, si, i, "cannot assign to '" + reg.name + "': it is read-only in " +
                                            std::string(ShaderTypeName(b.prog.type)) + " shaders");
            });
        }
}

void InferStorage(ProgramBuilder& b, Diagnostics* diags) {
    auto& regs = b.prog.registers;
    size_t n = regs.size();
    std::vector<char> varying(n, 0), fixed(n, 0);
    for (size_t r = 0; r < n; ++r) {
        const RegInfo& info = b.info[r];
        switch (regs[r].kind) {
        case RegisterKind::Constant: fixed[r] = 1; break;
        case RegisterKind::Global:
        case RegisterKind::Parameter:
            fixed[r] = 1;
            varying[r] = info.declared == StorageSpec::Varying;
            break;
        default:
            if (info.declared != StorageSpec::None || regs[r].type.base == BaseType::String) {
                fixed[r] = 1;
                varying[r] = info.declared == StorageSpec::Varying;
            }
            break;
        }
    }
    std::vector<std::vector<char>> loopVarying, loopExit;
    for (auto& seg : b.segments) {
        loopVarying.emplace_back(seg.size(), 0);
        loopExit.emplace_back(seg.size(), 0);
    }

    auto pass = [&](bool report) {
        bool changed = false;
        for (size_t si = 0; si < b.segments.size(); ++si) {
            const auto& seg = b.segments[si];
            auto& loops = loopVarying[si];
            auto& exits = loopExit[si];
            std::vector<Context> stack;
            for (size_t i = 0; i < seg.size(); ++i) {
                const Instruction& ins = seg[i];
                bool ctx = false;
                for (const Context& c : stack) ctx |= c.cond || c.exit;
                switch (ins.op) {
                case Opcode::if_: stack.push_back({ins.op, i, varying[size_t(ins.args[0])] != 0, false}); continue;
                case Opcode::else_: continue;
                case Opcode::loop_: stack.push_back({ins.op, i, loops[i] != 0, exits[i] != 0}); continue;
                case Opcode::looptest_:
                    if (varying[size_t(ins.args[0])] && !stack.empty() && !loops[stack.back().index]) {
                        loops[stack.back().index] = 1;
                        stack.back().cond = true;
                        changed = true;
                    }
                    continue;
                case Opcode::break_:
                case Opcode::continue_:
                    if (ctx) {
                        int depth = ins.args[0];
                        for (size_t k = stack.size(); k-- > 0 && depth > 0;) {
                            if (stack[k].op == Opcode::fnbegin_) break;
                            if (stack[k].op != Opcode::loop_) continue;
                            if (!exits[stack[k].index]) {
                                exits[stack[k].index] = 1;
                                changed = true;
                            }
                            stack[k].exit = true;
                            --depth;
                        }
                    }
                    continue;
                case Opcode::fnbegin_: stack.push_back({ins.op, i, false, false}); continue;
                case Opcode::fnreturn_:
                    if (ctx) {
                        for (size_t k = stack.size(); k-- > 0;) {
                            if (stack[k].op == Opcode::loop_ && !exits[stack[k].index]) {
                                exits[stack[k].index] = 1;
                                changed = true;
                            }
                            if (stack[k].op == Opcode::loop_ || stack[k].op == Opcode::fnbegin_) stack[k].exit = true;
                            if (stack[k].op == Opcode::fnbegin_) break;
                        }
                    }
                    continue;
                case Opcode::illuminance_:
                case Opcode::illuminate_:
                case Opcode::solar_: stack.push_back({ins.op, i, true, false}); break;
                case Opcode::endif_: case Opcode::endloop_: case Opcode::fnend_:
                case Opcode::endilluminance_: case Opcode::endilluminate_: case Opcode::endsolar_:
                    if (!stack.empty()) stack.pop_back();
                    continue;
                default: break;
                }
                // Plain instruction (the light statements' operands are read outside their body).
                bool srcVarying = false;
                std::vector<int> written;
                ForEachRegister(b.prog, ins, [&](int r, bool w) {
                    if (w) written.push_back(r);
                });
                ForEachRegister(b.prog, ins, [&](int r, bool w) {
                    if (!w && varying[size_t(r)] && std::find(written.begin(), written.end(), r) == written.end())
                        srcVarying = true;
                });
                bool implied =
                    ins.op == Opcode::call_ && BuiltinImpliesVarying(b.prog.builtins[size_t(ins.args[0])]);
                bool inCtx = ctx;
                for (int w : written) {
                    size_t r = size_t(w);
                    // Strings are uniform: a message-passing string result is too.
                    bool srcVar = srcVarying || (implied && regs[r].type.base != BaseType::String);
                    bool valueVarying = srcVar || (inCtx && !b.info[r].isTemp);
                    if (fixed[r]) {
                        // A uniform assigned under a varying condition is
                        // checked where it is read (CheckUniformLeaks).
                        if (report && diags && !varying[r] && regs[r].kind != RegisterKind::Constant && srcVar)
                            Report(*diags, b, si, i, VaryingValueMessage(b, r));
                    } else if (valueVarying && !varying[r]) {
                        varying[r] = 1;
                        changed = true;
                    }
                }
            }
        }
        return changed;
    };
    for (int iter = 0; iter < 100 && pass(false); ++iter) {
    }
    if (diags) {
        pass(true);
        CheckUniformLeaks(b, varying, loopVarying, *diags);
    }
    for (size_t r = 0; r < n; ++r) regs[r].varying = varying[r] != 0;
}

} // namespace slvm::compiler

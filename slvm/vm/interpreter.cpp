// The dispatch loop: one switch over the structured instruction stream,
// with masks for varying control flow. Each data operation has an unmasked
// and a masked loop (ForActive) over contiguous component planes.

#include "slvm/vm/exec.h"
#include "slvm/vm/lights.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

namespace slvm::vm {

namespace {

// What reading the clock twice costs (the least of many tries): the
// profiled loop takes it off each instruction's time, which would
// otherwise charge cheap instructions about twice what they cost.
uint64_t ClockPairNanoseconds() {
    static const uint64_t cost = [] {
        int64_t best = 1 << 30;
        for (int k = 0; k < 2000; ++k) {
            auto a = std::chrono::steady_clock::now();
            auto b = std::chrono::steady_clock::now();
            best = std::min<int64_t>(best, std::chrono::duration_cast<std::chrono::nanoseconds>(b - a).count());
        }
        return uint64_t(std::max<int64_t>(best, 0));
    }();
    return cost;
}

// Whether a varying register holds one value at every active point.
bool SameAtActive(const ValueView& v, const uint8_t* mask, int n) {
    if (!v.f || v.type.base == BaseType::String) return true;
    int first = 0;
    while (first < n && !mask[first]) ++first;
    if (first >= n) return true;
    const int comps = v.type.Components(), elems = v.type.arrayLen > 0 ? v.type.arrayLen : 1;
    for (int e = 0; e < elems; ++e)
        for (int c = 0; c < comps; ++c) {
            const float x = v.At(first, c, e);
            for (int i = first + 1; i < n; ++i)
                if (mask[i] && !(v.At(i, c, e) == x)) return false;
        }
    return true;
}

// Profiling: records whether a varying run of ins reads varying sources and
// whether they differ across the active points. Run for the instructions of
// the hint sites that need it, until a grid shows a difference.
void CheckInputs(const Exec& ex, const Instruction& ins, InstructionCounters& c) {
    ForEachRegister(ex.prog, ins, [&](int r, bool written) {
        const ValueView& v = ex.regs[r];
        if (written || !v.varying || c.inputsDiffer) return;
        c.varyingInput = true;
        if (!SameAtActive(v, ex.mask, ex.n)) c.inputsDiffer = true;
    });
}

int Planes(const ValueView& v) { return v.type.Components() * (v.type.arrayLen > 0 ? v.type.arrayLen : 1); }

// d = f(a) plane by plane.
template <class F>
void Map1(const Exec& ex, const ValueView& d, const ValueView& a, int planes, F f) {
    for (int k = 0; k < planes; ++k) {
        float* dp = d.f + k * d.compStride;
        const float* ap = a.f + k * a.compStride;
        if (!d.varying) {
            dp[0] = f(ap[0]);
        } else if (a.varying) {
            ForActive(ex, [&](int i) { dp[i] = f(ap[i]); });
        } else {
            float v = f(ap[0]);
            ForActive(ex, [&](int i) { dp[i] = v; });
        }
    }
}

// d = f(a, b) plane by plane.
template <class F>
void Map2(const Exec& ex, const ValueView& d, const ValueView& a, const ValueView& b, int planes, F f) {
    for (int k = 0; k < planes; ++k) {
        float* dp = d.f + k * d.compStride;
        const float* ap = a.f + k * a.compStride;
        const float* bp = b.f + k * b.compStride;
        if (!d.varying) {
            dp[0] = f(ap[0], bp[0]);
        } else if (a.varying && b.varying) {
            ForActive(ex, [&](int i) { dp[i] = f(ap[i], bp[i]); });
        } else if (a.varying) {
            float bv = bp[0];
            ForActive(ex, [&](int i) { dp[i] = f(ap[i], bv); });
        } else if (b.varying) {
            float av = ap[0];
            ForActive(ex, [&](int i) { dp[i] = f(av, bp[i]); });
        } else {
            float v = f(ap[0], bp[0]);
            ForActive(ex, [&](int i) { dp[i] = v; });
        }
    }
}

// Per point (once for a uniform destination).
template <class F>
void PerPoint(const Exec& ex, const ValueView& d, F f) {
    if (!d.varying) f(0);
    else ForActive(ex, f);
}

float SafeDiv(float a, float b) { return b == 0 ? 0.0f : a / b; }

void CopyValue(const Exec& ex, const ValueView& d, const ValueView& s) {
    if (d.type.base == BaseType::String) {
        int len = d.type.arrayLen > 0 ? d.type.arrayLen : 1;
        for (int e = 0; e < len; ++e) d.s[e] = s.s[e];
        return;
    }
    Map1(ex, d, s, Planes(d), [](float x) { return x; });
}

int ClampIndex(float x, int len, bool& outOfRange) {
    int i = std::isfinite(x) ? int(std::trunc(std::fmax(std::fmin(x, 1e9f), -1e9f))) : -1;
    if (i < 0 || i >= len) outOfRange = true;
    return i < 0 ? 0 : (i >= len ? len - 1 : i);
}

// Reports (once per place) an array index that was clamped at run time.
void ReportIndex(Exec& ex, const Instruction& ins, int len) {
    std::string file = ins.file >= 0 && size_t(ins.file) < ex.prog.files.size() ? ex.prog.files[size_t(ins.file)] : ex.prog.name;
    ex.grid.WarnOnce(file + ":" + std::to_string(ins.line) + ":" + std::to_string(ins.col) +
                     ": warning: array index out of range [0, " + std::to_string(len - 1) + "]; clamped");
}

bool EqualAt(const ValueView& a, const ValueView& b, int i) {
    if (a.type.base == BaseType::String) {
        int len = a.type.arrayLen > 0 ? a.type.arrayLen : 1;
        for (int e = 0; e < len; ++e)
            if (a.s[e] != b.s[e]) return false;
        return true;
    }
    int planes = Planes(a);
    for (int k = 0; k < planes; ++k)
        if (Get(a, i, k) != Get(b, i, k)) return false;
    return true;
}

void FromSpace(Exec& ex, const ValueView& d, const std::string& space, const ValueView& s) {
    BaseType t = d.type.base;
    if (t == BaseType::Color) {
        bool known = true;
        PerPoint(ex, d, [&](int i) {
            Vec3 rgb;
            if (!ColorToRgb(space, Get3(s, i), rgb)) {
                known = false;
                rgb = Get3(s, i);
            }
            Set3(d, i, rgb);
        });
        if (!known) ex.grid.WarnOnce("unknown color space \"" + space + "\"");
        return;
    }
    Mat4 toSpace = CurrentToSpace(ex, space);
    if (t == BaseType::Matrix) {
        PerPoint(ex, d, [&](int i) { SetM(d, i, Mul(toSpace, GetM(s, i))); });
        return;
    }
    Mat4 toCurrent = Inverse(toSpace);
    if (t == BaseType::Point) PerPoint(ex, d, [&](int i) { Set3(d, i, TransformPoint(Get3(s, i), toCurrent)); });
    else if (t == BaseType::Vector) PerPoint(ex, d, [&](int i) { Set3(d, i, TransformVector(Get3(s, i), toCurrent)); });
    else {
        Mat4 it = Transpose(Inverse(toCurrent));
        PerPoint(ex, d, [&](int i) { Set3(d, i, TransformVector(Get3(s, i), it)); });
    }
}

} // namespace

// Data instructions (not structured control flow).
static void ExecData(Exec& ex, const Instruction& ins, int pc) {
    ValueView* r = ex.regs;
    const int32_t* a = ins.args.data();
    switch (ins.op) {
    case Opcode::nop_: break;
    case Opcode::mov_: CopyValue(ex, r[a[0]], r[a[1]]); break;
    case Opcode::promote_: {
        const ValueView& d = r[a[0]];
        const ValueView& s = r[a[1]];
        if (d.type.Is(BaseType::Matrix)) {
            for (int k = 0; k < 16; ++k) {
                ValueView dk = d;
                dk.f = d.f + k * d.compStride;
                dk.type = Type(BaseType::Float);
                if (k % 5 == 0) Map1(ex, dk, s, 1, [](float x) { return x; });
                else Map1(ex, dk, s, 1, [](float) { return 0.0f; });
            }
        } else {
            for (int k = 0; k < 3; ++k) {
                ValueView dk = d;
                dk.f = d.f + k * d.compStride;
                Map1(ex, dk, s, 1, [](float x) { return x; });
            }
        }
        break;
    }
    case Opcode::neg_: Map1(ex, r[a[0]], r[a[1]], Planes(r[a[0]]), [](float x) { return -x; }); break;
    case Opcode::add_: Map2(ex, r[a[0]], r[a[1]], r[a[2]], Planes(r[a[0]]), [](float x, float y) { return x + y; }); break;
    case Opcode::sub_: Map2(ex, r[a[0]], r[a[1]], r[a[2]], Planes(r[a[0]]), [](float x, float y) { return x - y; }); break;
    case Opcode::mul_:
        if (r[a[0]].type.Is(BaseType::Matrix)) {
            const ValueView &d = r[a[0]], &x = r[a[1]], &y = r[a[2]];
            PerPoint(ex, d, [&](int i) { SetM(d, i, Mul(GetM(x, i), GetM(y, i))); });
        } else {
            Map2(ex, r[a[0]], r[a[1]], r[a[2]], Planes(r[a[0]]), [](float x, float y) { return x * y; });
        }
        break;
    case Opcode::div_:
        if (r[a[0]].type.Is(BaseType::Matrix)) {
            const ValueView &d = r[a[0]], &x = r[a[1]], &y = r[a[2]];
            PerPoint(ex, d, [&](int i) { SetM(d, i, Mul(GetM(x, i), Inverse(GetM(y, i)))); });
        } else {
            Map2(ex, r[a[0]], r[a[1]], r[a[2]], Planes(r[a[0]]), SafeDiv);
        }
        break;
    case Opcode::dot_: {
        const ValueView &d = r[a[0]], &x = r[a[1]], &y = r[a[2]];
        PerPoint(ex, d, [&](int i) { Ref(d, i) = Dot(Get3(x, i), Get3(y, i)); });
        break;
    }
    case Opcode::cross_: {
        const ValueView &d = r[a[0]], &x = r[a[1]], &y = r[a[2]];
        PerPoint(ex, d, [&](int i) { Set3(d, i, Cross(Get3(x, i), Get3(y, i))); });
        break;
    }
    case Opcode::eq_:
    case Opcode::ne_: {
        const ValueView &d = r[a[0]], &x = r[a[1]], &y = r[a[2]];
        bool want = ins.op == Opcode::eq_;
        if (x.type.Is(BaseType::Float) && y.type.Is(BaseType::Float)) {
            if (want) Map2(ex, d, x, y, 1, [](float p, float q) { return p == q ? 1.0f : 0.0f; });
            else Map2(ex, d, x, y, 1, [](float p, float q) { return p != q ? 1.0f : 0.0f; });
        } else {
            PerPoint(ex, d, [&](int i) { Ref(d, i) = EqualAt(x, y, i) == want ? 1.0f : 0.0f; });
        }
        break;
    }
    case Opcode::lt_: Map2(ex, r[a[0]], r[a[1]], r[a[2]], 1, [](float x, float y) { return x < y ? 1.0f : 0.0f; }); break;
    case Opcode::le_: Map2(ex, r[a[0]], r[a[1]], r[a[2]], 1, [](float x, float y) { return x <= y ? 1.0f : 0.0f; }); break;
    case Opcode::gt_: Map2(ex, r[a[0]], r[a[1]], r[a[2]], 1, [](float x, float y) { return x > y ? 1.0f : 0.0f; }); break;
    case Opcode::ge_: Map2(ex, r[a[0]], r[a[1]], r[a[2]], 1, [](float x, float y) { return x >= y ? 1.0f : 0.0f; }); break;
    case Opcode::and_:
        Map2(ex, r[a[0]], r[a[1]], r[a[2]], 1, [](float x, float y) { return (x != 0 && y != 0) ? 1.0f : 0.0f; });
        break;
    case Opcode::or_:
        Map2(ex, r[a[0]], r[a[1]], r[a[2]], 1, [](float x, float y) { return (x != 0 || y != 0) ? 1.0f : 0.0f; });
        break;
    case Opcode::not_: Map1(ex, r[a[0]], r[a[1]], 1, [](float x) { return x == 0 ? 1.0f : 0.0f; }); break;
    case Opcode::aref_: {
        const ValueView &d = r[a[0]], &arr = r[a[1]], &idx = r[a[2]];
        int len = arr.type.arrayLen > 0 ? arr.type.arrayLen : 1;
        bool bad = false;
        if (!idx.varying || d.type.base == BaseType::String) {
            CopyValue(ex, d, Element(arr, ClampIndex(idx.f[0], len, bad)));
        } else {
            int comps = d.type.Components();
            PerPoint(ex, d, [&](int i) {
                ValueView e = Element(arr, ClampIndex(Get(idx, i), len, bad));
                for (int c = 0; c < comps; ++c) Ref(d, i, c) = Get(e, i, c);
            });
        }
        if (bad) ReportIndex(ex, ins, len);
        break;
    }
    case Opcode::aset_: {
        const ValueView &arr = r[a[0]], &idx = r[a[1]], &v = r[a[2]];
        int len = arr.type.arrayLen > 0 ? arr.type.arrayLen : 1;
        bool bad = false;
        if (!idx.varying || arr.type.base == BaseType::String) {
            CopyValue(ex, Element(arr, ClampIndex(idx.f[0], len, bad)), v);
        } else {
            int comps = arr.type.Components();
            PerPoint(ex, arr, [&](int i) {
                ValueView e = Element(arr, ClampIndex(Get(idx, i), len, bad));
                for (int c = 0; c < comps; ++c) Ref(e, i, c) = Get(v, i, c);
            });
        }
        if (bad) ReportIndex(ex, ins, len);
        break;
    }
    case Opcode::triple_:
    case Opcode::matrix16_: {
        const ValueView& d = r[a[0]];
        int planes = ins.op == Opcode::triple_ ? 3 : 16;
        for (int k = 0; k < planes; ++k) {
            ValueView dk = d;
            dk.f = d.f + k * d.compStride;
            Map1(ex, dk, r[a[k + 1]], 1, [](float x) { return x; });
        }
        break;
    }
    case Opcode::fromspace_: FromSpace(ex, r[a[0]], r[a[1]].s[0], r[a[2]]); break;
    case Opcode::call_: {
        const BuiltinRef& ref = ex.prog.builtins[size_t(a[0])];
        int nargs = int(ins.args.size()) - 2;
        ValueView* argv[64];
        std::vector<ValueView*> big;
        ValueView** args = argv;
        if (nargs > 64) {
            big.resize(size_t(nargs));
            args = big.data();
        }
        bool uniform = true;
        for (int k = 0; k < nargs; ++k) {
            args[k] = &r[a[k + 2]];
            uniform &= !args[k]->varying;
        }
        ValueView* dest = a[1] >= 0 ? &r[a[1]] : nullptr;
        if (dest) uniform &= !dest->varying;
        CallContext call{ex, ins, ref, dest, args, nargs, uniform, pc};
        ex.shader.builtin(size_t(a[0]))(call);
        break;
    }
    default: break;
    }
}

namespace {

// Clears the points of a from m; returns the new count.
int Clear(uint8_t* m, const uint8_t* a, int n) {
    int c = 0;
    for (int i = 0; i < n; ++i) {
        m[i] = m[i] && !a[i];
        c += m[i];
    }
    return c;
}

} // namespace

template <bool Prof>
void Exec::Loop(int begin, int end) {
    const Instruction* code = prog.code.data();
    int pc = begin;
    auto setTop = [&]() {
        mask = frames.back().mask;
        count = frames.back().count;
    };
    auto popFrame = [&]() {
        masks.Release(frames.back().maskMark);
        frames.pop_back();
        setTop();
    };
    // Removes the active points from the frames up to a loop or function.
    auto leave = [&](int depth, bool isContinue, bool isReturn) {
        size_t mark = masks.Mark();
        uint8_t* act = masks.Alloc(n);
        std::memcpy(act, mask, size_t(n));
        int loops = 0;
        for (size_t k = frames.size(); k-- > 0;) {
            Frame& f = frames[k];
            f.count = Clear(f.mask, act, n);
            if (f.kind == Frame::If && f.other) f.otherCount = Clear(f.other, act, n);
            if (f.kind == Frame::Fn && isReturn) break;
            if (f.kind == Frame::Loop && !isReturn) {
                ++loops;
                bool target = loops == depth;
                if (target && isContinue) f.dirty = true;
                else f.otherCount = Clear(f.other, act, n);
                if (target) break;
            } else if (f.kind == Frame::Loop) {
                f.otherCount = Clear(f.other, act, n);
            }
        }
        masks.Release(mark);
        setTop();
    };
    uint64_t clockCost = 0;
    if constexpr (Prof) clockCost = ClockPairNanoseconds();
    while (pc < end) {
        const Instruction& ins = code[pc];
        std::chrono::steady_clock::time_point t0;
        uint64_t nested0 = 0;
        int activeBefore = count;
        if constexpr (Prof) {
            t0 = std::chrono::steady_clock::now();
            nested0 = grid.nestedNanoseconds;
        }
        int at = pc;
        bool counted = true, uniformExec = false;
        switch (ins.op) {
        case Opcode::if_: {
            if (count == 0) {
                int m = ins.match;
                pc = (code[m].op == Opcode::else_ ? code[m].match : m) + 1;
                counted = false;
                break;
            }
            const ValueView& c = regs[ins.args[0]];
            Frame f;
            f.kind = Frame::If;
            f.begin = pc;
            f.maskMark = masks.Mark();
            f.varyingCond = c.varying;
            uniformExec = !c.varying;
            int ct;
            uint8_t* t = nullptr;
            if (!c.varying) {
                ct = c.f[0] != 0 ? count : 0;
            } else {
                t = masks.Alloc(n);
                ct = 0;
                for (int i = 0; i < n; ++i) {
                    t[i] = mask[i] && c.f[i] != 0;
                    ct += t[i];
                }
            }
            if (ct == count) {
                f.mask = mask;
                f.count = count;
                f.other = nullptr;
                f.otherCount = 0;
            } else if (ct == 0) {
                f.mask = mask;
                f.count = 0;
                f.other = mask;
                f.otherCount = count;
            } else {
                f.mask = t;
                f.count = ct;
                f.other = masks.Alloc(n);
                for (int i = 0; i < n; ++i) f.other[i] = mask[i] && !t[i];
                f.otherCount = count - ct;
            }
            frames.push_back(f);
            if (ct == 0) {
                // Nothing in the then part: go to the else (or endif).
                frames.back().count = 0;
                mask = frames.back().mask;
                count = 0;
                pc = ins.match;
            } else {
                setTop();
                ++pc;
            }
            break;
        }
        case Opcode::else_: {
            Frame& f = frames.back();
            uniformExec = !f.varyingCond;
            if (f.otherCount == 0) {
                pc = ins.match; // endif pops
            } else {
                f.mask = f.other;
                f.count = f.otherCount;
                f.other = nullptr;
                f.otherCount = 0;
                setTop();
                ++pc;
            }
            break;
        }
        case Opcode::endif_:
            popFrame();
            ++pc;
            counted = false;
            break;
        case Opcode::loop_: {
            if (count == 0) {
                pc = ins.match + 1;
                counted = false;
                break;
            }
            if constexpr (Prof) {
                // A loop with a uniform condition runs its bookkeeping once per grid.
                for (int k = pc + 1; k < ins.match; ++k)
                    if (code[k].op == Opcode::looptest_ && code[k].match == ins.match) {
                        uniformExec = !regs[code[k].args[0]].varying;
                        break;
                    }
            }
            Frame f;
            f.kind = Frame::Loop;
            f.begin = pc;
            f.maskMark = masks.Mark();
            f.mask = masks.Alloc(n);
            f.other = masks.Alloc(n);
            std::memcpy(f.mask, mask, size_t(n));
            std::memcpy(f.other, mask, size_t(n));
            f.count = f.otherCount = count;
            frames.push_back(f);
            setTop();
            ++pc;
            break;
        }
        case Opcode::looptest_: {
            Frame& f = frames.back();
            const ValueView& c = regs[ins.args[0]];
            uniformExec = !c.varying;
            if (f.count == 0) {
                // every point left during the condition code
            } else if (!c.varying) {
                if (c.f[0] == 0) f.count = f.otherCount = 0;
            } else {
                f.varyingCond = true;
                int k = 0;
                for (int i = 0; i < n; ++i) {
                    uint8_t v = f.mask[i] && c.f[i] != 0;
                    f.mask[i] = v;
                    f.other[i] = v;
                    k += v;
                }
                f.count = f.otherCount = k;
            }
            if (f.count == 0) {
                f.otherCount = 0;
                popFrame();
                pc = ins.match + 1;
            } else {
                setTop();
                ++pc;
            }
            break;
        }
        case Opcode::loopnext_:
        case Opcode::endloop_: {
            Frame& f = frames.back();
            uniformExec = !f.varyingCond;
            if (f.dirty) {
                std::memcpy(f.mask, f.other, size_t(n));
                f.count = f.otherCount;
                f.dirty = false;
            }
            if (ins.op == Opcode::loopnext_) {
                setTop();
                ++pc;
            } else if (f.otherCount == 0) {
                popFrame();
                ++pc;
            } else {
                setTop();
                pc = f.begin + 1;
            }
            break;
        }
        case Opcode::break_:
        case Opcode::continue_:
            if (count > 0) leave(ins.args[0], ins.op == Opcode::continue_, false);
            ++pc;
            break;
        case Opcode::fnbegin_: {
            if (count == 0) {
                pc = ins.match + 1;
                counted = false;
                break;
            }
            Frame f;
            f.kind = Frame::Fn;
            f.begin = pc;
            f.maskMark = masks.Mark();
            f.mask = masks.Alloc(n);
            std::memcpy(f.mask, mask, size_t(n));
            f.count = count;
            frames.push_back(f);
            setTop();
            ++pc;
            break;
        }
        case Opcode::fnreturn_:
            if (count > 0) leave(0, false, true);
            ++pc;
            break;
        case Opcode::fnend_:
            popFrame();
            ++pc;
            counted = false;
            break;
        case Opcode::illuminance_:
            if (count == 0) {
                pc = ins.match + 1;
                counted = false;
                break;
            }
            pc = BeginIlluminance(*this, pc) ? pc + 1 : ins.match + 1;
            break;
        case Opcode::endilluminance_: pc = NextIlluminance(*this) ? frames.back().begin + 1 : pc + 1; break;
        case Opcode::illuminate_:
        case Opcode::solar_:
            if (count == 0) {
                pc = ins.match + 1;
                counted = false;
                break;
            }
            pc = BeginIlluminate(*this, pc) ? pc + 1 : ins.match + 1;
            break;
        case Opcode::endilluminate_:
        case Opcode::endsolar_:
            popFrame();
            ++pc;
            counted = false;
            break;
        default:
            if (count == 0) {
                ++pc;
                counted = false;
                break;
            }
            if constexpr (Prof) {
                uniformExec = true;
                for (size_t k = 0; k < ins.args.size(); ++k) {
                    char kind = OperandKind(GetOpcodeInfo(ins.op).operands, k);
                    if ((kind == 'd' || kind == 'D' || kind == 'u' || kind == 'a' || kind == 's') && ins.args[k] >= 0 &&
                        regs[ins.args[k]].varying)
                        uniformExec = false;
                }
                if (!uniformExec && profile && profile->checkInputs[size_t(pc)] &&
                    !profile->instructions[size_t(pc)].inputsDiffer)
                    CheckInputs(*this, ins, profile->instructions[size_t(pc)]);
            }
            ExecData(*this, ins, pc);
            ++pc;
            break;
        }
        if constexpr (Prof) {
            if (counted && profile) {
                InstructionCounters& c = profile->instructions[size_t(at)];
                ++c.executions;
                if (uniformExec) ++c.uniformExecutions;
                else ++c.varyingExecutions;
                c.activePoints += uint64_t(uniformExec ? 1 : activeBefore);
                c.gridPoints += uint64_t(uniformExec ? 1 : n);
                // Own time: runs nested in the instruction (lights) count in their own shader.
                uint64_t spent = uint64_t(
                    std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0)
                        .count());
                uint64_t nested = grid.nestedNanoseconds - nested0 + clockCost;
                c.nanoseconds += spent > nested ? spent - nested : 0;
            }
        } else {
            (void)at;
            (void)counted;
            (void)uniformExec;
            (void)activeBefore;
            (void)t0;
            (void)nested0;
            (void)clockCost;
        }
    }
}

void Exec::Execute(int begin, int end) {
    if (profile) Loop<true>(begin, end);
    else Loop<false>(begin, end);
}

template void Exec::Loop<true>(int, int);
template void Exec::Loop<false>(int, int);

} // namespace slvm::vm

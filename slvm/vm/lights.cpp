#include "slvm/vm/lights.h"

#include <cmath>
#include <cstring>

namespace slvm::vm {

namespace {

constexpr float kPi = 3.14159265358979323846f;

bool HasCategory(const LightResult& l, const std::string& c) {
    for (const std::string& x : l.categories)
        if (x == c) return true;
    return false;
}

bool CategoryMatches(const LightResult& l, const std::string& cat) {
    if (cat.empty()) return true;
    if (cat[0] == '-') return !HasCategory(l, cat.substr(1));
    return HasCategory(l, cat);
}

void SetTop(Exec& ex) {
    ex.mask = ex.frames.back().mask;
    ex.count = ex.frames.back().count;
}

void PopFrame(Exec& ex) {
    ex.masks.Release(ex.frames.back().maskMark);
    ex.frames.pop_back();
    SetTop(ex);
}

} // namespace

void EnsureLights(Exec& ex) { ex.grid.RunLights(); }

bool BeginIlluminance(Exec& ex, int pc) {
    EnsureLights(ex);
    Frame f;
    f.kind = Frame::Illuminance;
    f.begin = pc;
    f.maskMark = ex.masks.Mark();
    f.parent = ex.mask;
    f.parentCount = ex.count;
    f.mask = ex.masks.Alloc(ex.n);
    f.light = 0;
    f.varyingCond = true;
    ex.frames.push_back(f);
    return NextIlluminance(ex);
}

Vec3 TowardsLight(const LightResult& l, int n, int i, Vec3 axis) {
    if (l.omni) return axis;
    Vec3 D(-l.L[i], -l.L[n + i], -l.L[2 * n + i]);
    if (l.spread.empty()) return D;
    float spread = l.spread[size_t(i)];
    if (!(spread > 0)) return D;
    float len = Length(D), al = Length(axis);
    if (len == 0 || al == 0) return D;
    Vec3 d = D * (1 / len), a = axis * (1 / al);
    float c = std::fmax(-1.0f, std::fmin(1.0f, Dot(d, a)));
    float theta = std::acos(c);
    if (theta <= spread) return a * len;
    // Rotate d towards a by the cone's half-angle.
    Vec3 t = a - d * c;
    float tl = Length(t);
    if (tl == 0) return D; // a opposite d: every direction of the cone is as near
    return (d * std::cos(spread) + t * (std::sin(spread) / tl)) * len;
}

bool NextIlluminance(Exec& ex) {
    Frame& f = ex.frames.back();
    const Instruction& ins = ex.prog.code[size_t(f.begin)];
    const int32_t* a = ins.args.data();
    const ValueView* pos = a[1] >= 0 ? &ex.regs[a[1]] : nullptr;
    const ValueView* axis = a[2] >= 0 ? &ex.regs[a[2]] : nullptr;
    const ValueView* angle = a[3] >= 0 ? &ex.regs[a[3]] : nullptr;
    std::string cat = a[0] >= 0 ? ex.regs[a[0]].s[0] : std::string();
    ShadingGrid& g = ex.grid;
    const int n = ex.n;
    float* Lg = g.Global("L");
    float* Clg = g.Global("Cl");
    float* Olg = g.HasGlobal("Ol") ? g.Global("Ol") : nullptr;
    const float* Ng = axis ? nullptr : g.Global("N");
    const float* P = pos ? g.Global("P") : nullptr;
    for (size_t k = f.light; k < g.LightCount(); ++k) {
        const LightResult& l = g.Light(k);
        if (l.ambient || !CategoryMatches(l, cat)) continue;
        int cnt = 0;
        for (int i = 0; i < n; ++i) {
            uint8_t m = f.parent[i] && l.lit[size_t(i)];
            if (m) {
                Vec3 ax = axis ? Get3(*axis, i) : Vec3(Ng[i], Ng[n + i], Ng[2 * n + i]);
                Vec3 Ls = TowardsLight(l, n, i, ax);
                // A light at a point is seen from position, not from Ps.
                if (pos && l.positional && !l.omni)
                    Ls = Ls + Vec3(P[i], P[n + i], P[2 * n + i]) - Get3(*pos, i);
                if (axis) {
                    float ang = angle ? Get(*angle, i) : kPi;
                    if (ang < kPi) m = Dot(Ls, ax) >= std::cos(ang) * Length(Ls) * Length(ax);
                }
                if (m) {
                    Lg[i] = Ls.x;
                    Lg[n + i] = Ls.y;
                    Lg[2 * n + i] = Ls.z;
                    for (int c = 0; c < 3; ++c) Clg[c * n + i] = l.Cl[c * n + i];
                    if (Olg)
                        for (int c = 0; c < 3; ++c) Olg[c * n + i] = l.Ol[c * n + i];
                }
            }
            f.mask[i] = m;
            cnt += m;
        }
        if (cnt == 0) continue;
        f.count = cnt;
        f.light = k + 1;
        g.currentLight = &l;
        SetTop(ex);
        return true;
    }
    g.currentLight = nullptr;
    PopFrame(ex);
    return false;
}

bool BeginIlluminate(Exec& ex, int pc) {
    const Instruction& ins = ex.prog.code[size_t(pc)];
    const int32_t* a = ins.args.data();
    ShadingGrid& g = ex.grid;
    const int n = ex.n;
    float* L = ex.light ? ex.light->L : g.Global("L");
    const float* P = g.Global("P");
    Frame f;
    f.kind = ins.op == Opcode::solar_ ? Frame::Solar : Frame::Illuminate;
    f.begin = pc;
    f.maskMark = ex.masks.Mark();
    f.mask = ex.masks.Alloc(n);
    f.varyingCond = true;
    int cnt = 0;
    if (ins.op == Opcode::illuminate_) {
        const ValueView& pos = ex.regs[a[0]];
        const ValueView* axis = a[1] >= 0 ? &ex.regs[a[1]] : nullptr;
        const ValueView* angle = a[2] >= 0 ? &ex.regs[a[2]] : nullptr;
        if (ex.light) ex.light->positional = true;
        for (int i = 0; i < n; ++i) {
            uint8_t m = ex.mask[i];
            if (m) {
                Vec3 Lv = Vec3(P[i], P[n + i], P[2 * n + i]) - Get3(pos, i);
                L[i] = Lv.x;
                L[n + i] = Lv.y;
                L[2 * n + i] = Lv.z;
                if (axis) {
                    float ang = angle ? Get(*angle, i) : kPi;
                    Vec3 ax = Get3(*axis, i);
                    m = ang >= kPi || Dot(Lv, ax) >= std::cos(ang) * Length(Lv) * Length(ax);
                }
            }
            f.mask[i] = m;
            cnt += m;
        }
    } else {
        const ValueView* axis = a[0] >= 0 ? &ex.regs[a[0]] : nullptr;
        const ValueView* angle = a[1] >= 0 ? &ex.regs[a[1]] : nullptr;
        if (!axis && ex.light) ex.light->omni = true;
        // A cone of directions: remember its half-angle per point.
        bool cone = axis && angle && (angle->varying || angle->f[0] > 0);
        if (cone && ex.light && ex.light->spread.empty()) ex.light->spread.assign(size_t(n), 0.0f);
        for (int i = 0; i < n; ++i) {
            uint8_t m = ex.mask[i];
            if (m) {
                Vec3 Lv = axis ? Get3(*axis, i) : Vec3();
                L[i] = Lv.x;
                L[n + i] = Lv.y;
                L[2 * n + i] = Lv.z;
                if (cone && ex.light) ex.light->spread[size_t(i)] = std::fmin(std::fmax(Get(*angle, i), 0.0f), kPi);
            }
            f.mask[i] = m;
            cnt += m;
        }
    }
    if (ex.light)
        for (int i = 0; i < n; ++i) ex.light->lit[size_t(i)] |= f.mask[i];
    if (cnt == 0) {
        ex.masks.Release(f.maskMark);
        return false;
    }
    f.count = cnt;
    ex.frames.push_back(f);
    SetTop(ex);
    return true;
}

void FinishLightResult(ShadingGrid& grid, LightResult& l) {
    ValueView cat = grid.Parameter(*l.inst, "__category");
    if (cat.s && cat.type.Is(BaseType::String)) {
        const std::string& s = cat.s[0];
        size_t start = 0;
        while (start <= s.size()) {
            size_t end = s.find(',', start);
            if (end == std::string::npos) end = s.size();
            std::string item = s.substr(start, end - start);
            while (!item.empty() && item.front() == ' ') item.erase(item.begin());
            while (!item.empty() && item.back() == ' ') item.pop_back();
            if (!item.empty()) l.categories.push_back(item);
            start = end + 1;
        }
    }
    ValueView nd = grid.Parameter(*l.inst, "__nondiffuse");
    if (nd.f && nd.type.Is(BaseType::Float)) l.nondiffuse = nd.f[0] != 0;
    ValueView ns = grid.Parameter(*l.inst, "__nonspecular");
    if (ns.f && ns.type.Is(BaseType::Float)) l.nonspecular = ns.f[0] != 0;
}

} // namespace slvm::vm

#include "slvm/vm/shading_grid.h"

#include "slvm/vm/exec.h"
#include "slvm/vm/lights.h"

#include <algorithm>
#include <chrono>
#include <cstring>

namespace slvm::vm {

namespace {

struct GlobalDesc {
    const char* name;
    int comps;
    bool varying;
};

constexpr GlobalDesc kGlobals[] = {
    {"P", 3, true},     {"N", 3, true},     {"Ng", 3, true},   {"I", 3, true},      {"E", 3, false},
    {"Cs", 3, true},    {"Os", 3, true},    {"u", 1, true},    {"v", 1, true},      {"s", 1, true},
    {"t", 1, true},     {"du", 1, true},    {"dv", 1, true},   {"dPdu", 3, true},   {"dPdv", 3, true},
    {"dPdtime", 3, true}, {"time", 1, false}, {"dtime", 1, false}, {"L", 3, true},  {"Cl", 3, true},
    {"Ol", 3, true},    {"Ci", 3, true},    {"Oi", 3, true},   {"alpha", 1, true},  {"ncomps", 1, false},
};

const GlobalDesc* FindGlobalDesc(std::string_view name) {
    for (const GlobalDesc& g : kGlobals)
        if (name == g.name) return &g;
    return nullptr;
}

} // namespace

ShadingGrid::ShadingGrid(RendererServices& services) : services_(services) {}
ShadingGrid::~ShadingGrid() = default;

MaskPool& ShadingGrid::MaskPoolAt(int d) {
    while (int(maskPools_.size()) <= d) maskPools_.push_back(std::make_unique<MaskPool>());
    return *maskPools_[size_t(d)];
}

void ShadingGrid::Begin(int nu, int nv) {
    nu_ = nu < 1 ? 1 : nu;
    nv_ = nv < 1 ? 1 : nv;
    n_ = nu_ * nv_;
    globals_.clear();
    spacingKnown_[0] = spacingKnown_[1] = false;
    blockIndex_ = 0;
    blockUsed_ = 0;
    stringBlocksUsed_ = 0;
    runsUsed_ = 0;
    lights_.clear();
    lightInstances_.clear();
    lightsDone_ = false;
    surface_ = displacement_ = atmosphere_ = nullptr;
    currentLight = nullptr;
}

float* ShadingGrid::AllocFloats(size_t count) {
    count = (count + 7) & ~size_t(7); // keep 32-byte alignment
    while (true) {
        if (blockIndex_ < blocks_.size()) {
            Block& b = blocks_[blockIndex_];
            if (blockUsed_ + count <= b.size) {
                float* p = b.data.get() + blockUsed_;
                blockUsed_ += count;
                return p;
            }
            ++blockIndex_;
            blockUsed_ = 0;
            continue;
        }
        Block b;
        b.size = std::max<size_t>(count, 1 << 16);
        b.data.reset(new float[b.size]);
        blocks_.push_back(std::move(b));
    }
}

std::string* ShadingGrid::AllocStrings(size_t count) {
    if (stringBlocksUsed_ == stringBlocks_.size() || stringBlocks_[stringBlocksUsed_].second < count) {
        if (stringBlocksUsed_ == stringBlocks_.size()) stringBlocks_.emplace_back();
        stringBlocks_[stringBlocksUsed_] = {std::make_unique<std::string[]>(count), count};
    }
    std::string* p = stringBlocks_[stringBlocksUsed_++].first.get();
    for (size_t k = 0; k < count; ++k) p[k].clear();
    return p;
}

float* ShadingGrid::Global(std::string_view name) {
    if (name == "Ps") name = "P";
    for (GlobalBuffer& g : globals_)
        if (g.name == name) return g.data;
    const GlobalDesc* d = FindGlobalDesc(name);
    if (!d) return nullptr;
    GlobalBuffer g;
    g.name = std::string(name);
    g.comps = d->comps;
    g.varying = d->varying;
    size_t size = size_t(d->comps) * (d->varying ? size_t(n_) : 1);
    g.data = AllocFloats(size);
    std::memset(g.data, 0, size * sizeof(float));
    if (name == "ncomps") g.data[0] = 3;
    globals_.push_back(g);
    spacingKnown_[0] = spacingKnown_[1] = false;
    return g.data;
}

const float* ShadingGrid::SpacingPlane(int axis) {
    if (!spacingKnown_[axis]) {
        const char* name = axis == 0 ? "du" : "dv";
        spacing_[axis] = HasGlobal(name) ? Global(name) : nullptr;
        spacingKnown_[axis] = true;
    }
    return spacing_[axis];
}

bool ShadingGrid::HasGlobal(std::string_view name) const {
    if (name == "Ps") name = "P";
    for (const GlobalBuffer& g : globals_)
        if (g.name == name) return true;
    return false;
}

ValueView ShadingGrid::GlobalView(std::string_view name) {
    ValueView v;
    float* p = Global(name);
    if (!p) return v;
    const GlobalDesc* d = FindGlobalDesc(name == "Ps" ? "P" : name);
    v.type = Type(d->comps == 1 ? BaseType::Float : (name == "Cs" || name == "Os" || name == "Ci" || name == "Oi" ||
                                                           name == "Cl" || name == "Ol")
                                                          ? BaseType::Color
                                                          : BaseType::Point);
    if (name == "N" || name == "Ng") v.type = Type(BaseType::Normal);
    if (name == "I" || name == "L" || name == "dPdu" || name == "dPdv" || name == "dPdtime") v.type = Type(BaseType::Vector);
    v.varying = d->varying;
    v.f = p;
    v.compStride = d->varying ? n_ : 1;
    v.pointStride = d->varying ? 1 : 0;
    return v;
}

void ShadingGrid::SetLights(std::vector<const ShaderInstance*> lights) {
    lightInstances_ = std::move(lights);
    lights_.clear();
    lightsDone_ = false;
}

size_t ShadingGrid::LightCount() const { return lights_.size(); }
const LightResult& ShadingGrid::Light(size_t k) const { return *lights_[k]; }

ValueView ShadingGrid::LightGlobal(size_t k, std::string_view name) const {
    ValueView v;
    if (k >= lights_.size()) return v;
    const LightResult& l = *lights_[k];
    if (name == "L") v.f = l.L, v.type = Type(BaseType::Vector);
    else if (name == "Cl") v.f = l.Cl, v.type = Type(BaseType::Color);
    else if (name == "Ol") v.f = l.Ol, v.type = Type(BaseType::Color);
    else return v;
    v.varying = true;
    v.compStride = n_;
    v.pointStride = 1;
    return v;
}

const ShaderInstance* ShadingGrid::Bound(std::string_view role) const {
    if (role == "surface") return surface_;
    if (role == "displacement") return displacement_;
    if (role == "atmosphere") return atmosphere_;
    return nullptr;
}

RunRecord* ShadingGrid::FindRun(const ShaderInstance* inst) {
    if (!inst) return nullptr;
    for (size_t k = runsUsed_; k-- > 0;)
        if (runs_[k]->inst == inst) return runs_[k].get();
    return nullptr;
}

void ShadingGrid::WarnOnce(const std::string& message) {
    if (std::find(warned_.begin(), warned_.end(), message) != warned_.end()) return;
    warned_.push_back(message);
    services_.Warning(message);
}

ValueView ShadingGrid::Parameter(const ShaderInstance& inst, std::string_view name) {
    RunRecord* r = FindRun(&inst);
    if (!r) return {};
    const Program& p = r->shader->program();
    int k = p.FindParameter(name);
    if (k < 0) return {};
    return r->regs[size_t(p.parameters[size_t(k)].reg)];
}

void ShadingGrid::RunLights() {
    if (lightsDone_) return;
    lightsDone_ = true;
    const size_t plane3 = size_t(3 * n_);
    for (const ShaderInstance* li : lightInstances_) {
        if (!li || !li->shader) continue;
        auto res = std::make_unique<LightResult>();
        res->inst = li;
        // The light's L, Cl and Ol live in the light's own buffers (its
        // global registers point there), so nothing is copied afterwards.
        // Cl and Ol start from zero; L is set by illuminate/solar wherever
        // it is used, so it is cleared only where the light reads it first.
        const Program& lp = li->shader->program();
        auto reads = [&](const char* g) {
            return std::binary_search(lp.globalsRead.begin(), lp.globalsRead.end(), std::string(g));
        };
        res->L = AllocFloats(plane3);
        res->Cl = AllocFloats(plane3);
        res->Ol = AllocFloats(plane3);
        std::memset(res->Cl, 0, plane3 * sizeof(float));
        std::memset(res->Ol, 0, plane3 * sizeof(float));
        if (reads("L")) std::memset(res->L, 0, plane3 * sizeof(float));
        res->lit.assign(size_t(n_), 0);
        runningLight = res.get();
        std::string error;
        RunSimd(*li, &error);
        runningLight = nullptr;
        res->run = FindRun(li);
        res->ambient = li->shader->isAmbientLight();
        if (res->ambient) std::fill(res->lit.begin(), res->lit.end(), 1);
        // Unlit points keep no stale direction.
        for (int i = 0; i < n_; ++i)
            if (!res->lit[size_t(i)])
                for (int c = 0; c < 3; ++c) res->L[size_t(c * n_ + i)] = 0;
        FinishLightResult(*this, *res);
        lights_.push_back(std::move(res));
    }
}

bool ShadingGrid::Run(const ShaderInstance& inst, std::string* error) {
    if (!inst.shader) {
        if (error) *error = "no shader";
        return false;
    }
    if (options.scalarReference && n_ > 1) return RunScalar(inst, error);
    return RunSimd(inst, error);
}

namespace {

// Number of float planes of a numeric register view (0 for strings).
int ViewPlanes(const ValueView& v) {
    int comps = v.type.base == BaseType::Bool ? 1 : v.type.Components();
    return comps * (v.type.arrayLen > 0 ? v.type.arrayLen : 1);
}

// Copies the non-global registers of src at point si to dst at point di
// (uniform registers: their one value).
void CopyRegisters(const Program& prog, RunRecord& dst, int di, const RunRecord& src, int si) {
    for (size_t k = 0; k < prog.registers.size(); ++k) {
        if (prog.registers[k].kind == RegisterKind::Global) continue;
        const ValueView& s = src.regs[k];
        ValueView& d = dst.regs[k];
        if (s.type.base == BaseType::String) {
            int len = s.type.arrayLen > 0 ? s.type.arrayLen : 1;
            for (int e = 0; e < len; ++e) d.s[e] = s.s[e];
            continue;
        }
        int planes = ViewPlanes(s);
        for (int c = 0; c < planes; ++c)
            d.f[c * d.compStride + di * d.pointStride] = s.f[c * s.compStride + si * s.pointStride];
    }
}

// The instance with per-point (varying) parameter values cut to point i
// of a grid of n points.
ShaderInstance PointInstance(const ShaderInstance& inst, int i, int n) {
    ShaderInstance r = inst;
    const Program& prog = inst.shader->program();
    for (auto& [name, pv] : r.params) {
        int k = prog.FindParameter(name);
        if (k < 0 || pv.floats.empty()) continue;
        const Register& reg = prog.registers[size_t(prog.parameters[size_t(k)].reg)];
        int planes = reg.type.Components() * (reg.type.arrayLen > 0 ? reg.type.arrayLen : 1);
        if (!reg.varying || n <= 1 || pv.floats.size() != size_t(planes) * size_t(n)) continue;
        std::vector<float> one(static_cast<size_t>(planes));
        for (int c = 0; c < planes; ++c) one[size_t(c)] = pv.floats[size_t(c) * size_t(n) + size_t(i)];
        pv.floats = std::move(one);
    }
    return r;
}

} // namespace

// The reference path: every point runs alone on a one-point grid holding
// that point's globals, parameter values and the runs of the shaders that
// ran before on this grid (message passing); afterwards the point's
// registers and light results are gathered back, so outputs, later message
// passing and the light caches read exactly as after a SIMD run.
bool ShadingGrid::RunScalar(const ShaderInstance& inst, std::string* error) {
    if (!scalarChild_) scalarChild_ = std::make_unique<ShadingGrid>(services_);
    ShadingGrid& child = *scalarChild_;
    const size_t earlierRuns = runsUsed_;
    RunRecord* whole = BindRun(inst, error);
    if (!whole) return false;
    const bool lightsBefore = lightsDone_;
    for (int i = 0; i < n_; ++i) {
        child.Begin(1, 1);
        child.options = options;
        child.options.scalarReference = false;
        child.pointBase = pointBase + i;
        for (const GlobalBuffer& g : globals_) {
            float* dst = child.Global(g.name);
            for (int c = 0; c < g.comps; ++c) dst[c] = g.varying ? g.data[c * n_ + i] : g.data[c];
        }
        // The shaders that ran before, cut to this point.
        for (size_t r = 0; r < earlierRuns; ++r) {
            const RunRecord& src = *runs_[r];
            RunRecord* cr = child.BindRun(*src.inst, error);
            if (!cr) return false;
            CopyRegisters(src.shader->program(), *cr, 0, src, i);
        }
        child.SetSurface(surface_);
        child.SetDisplacement(displacement_);
        child.SetAtmosphere(atmosphere_);
        child.SetLights(lightInstances_);
        ShaderInstance pi = PointInstance(inst, i, n_);
        if (!child.RunSimd(pi, error)) return false;
        CopyRegisters(inst.shader->program(), *whole, i, *child.FindRun(&pi), 0);
        for (const GlobalBuffer& g : child.globals_) {
            float* dst = Global(g.name);
            if (!dst) continue;
            bool varying = FindGlobalDesc(g.name)->varying;
            for (int c = 0; c < g.comps; ++c) {
                if (varying) dst[c * n_ + i] = g.data[c];
                else if (i == 0) dst[c] = g.data[c];
            }
        }
        // Lights the point evaluated: gather them into this grid's cache.
        if (!lightsBefore && child.lightsDone_) {
            if (i == 0) {
                lightsDone_ = true;
                lights_.clear();
                for (const auto& cl : child.lights_) {
                    auto res = std::make_unique<LightResult>();
                    res->inst = cl->inst;
                    res->L = AllocFloats(size_t(3 * n_));
                    res->Cl = AllocFloats(size_t(3 * n_));
                    res->Ol = AllocFloats(size_t(3 * n_));
                    res->lit.assign(size_t(n_), 0);
                    res->ambient = cl->ambient;
                    res->omni = cl->omni;
                    res->categories = cl->categories;
                    res->nondiffuse = cl->nondiffuse;
                    res->nonspecular = cl->nonspecular;
                    res->run = BindRun(*cl->inst, error);
                    if (!res->run) return false;
                    lights_.push_back(std::move(res));
                }
            }
            for (size_t k = 0; k < lights_.size() && k < child.lights_.size(); ++k) {
                LightResult& d = *lights_[k];
                const LightResult& sl = *child.lights_[k];
                for (int c = 0; c < 3; ++c) {
                    d.L[c * n_ + i] = sl.L[c];
                    d.Cl[c * n_ + i] = sl.Cl[c];
                    d.Ol[c * n_ + i] = sl.Ol[c];
                }
                d.lit[size_t(i)] = sl.lit[0];
                d.positional |= sl.positional;
                if (!sl.spread.empty()) {
                    if (d.spread.empty()) d.spread.assign(size_t(n_), 0.0f);
                    d.spread[size_t(i)] = sl.spread[0];
                }
                if (sl.run) CopyRegisters(sl.inst->shader->program(), *d.run, i, *sl.run, 0);
            }
        }
    }
    return true;
}

RunRecord* ShadingGrid::BindRun(const ShaderInstance& inst, std::string* error) {
    const Shader& sh = *inst.shader;
    const Program& prog = sh.program();
    if (runsUsed_ == runs_.size()) runs_.push_back(std::make_unique<RunRecord>());
    RunRecord& rec = *runs_[runsUsed_++];
    rec.inst = &inst;
    rec.shader = &sh;
    rec.regs.assign(prog.registers.size(), ValueView());
    for (size_t k = 0; k < prog.registers.size(); ++k) {
        const Register& reg = prog.registers[k];
        ValueView& v = rec.regs[k];
        v.type = reg.type;
        int len = reg.type.arrayLen > 0 ? reg.type.arrayLen : 1;
        if (reg.kind == RegisterKind::Global) {
            ValueView g = GlobalView(reg.name);
            if (!g.f) {
                if (error) *error = "unknown global '" + reg.name + "'";
                --runsUsed_;
                return nullptr;
            }
            if (runningLight) {
                // A light's L, Cl and Ol are its own (see RunLights).
                if (reg.name == "L") g.f = runningLight->L;
                else if (reg.name == "Cl") g.f = runningLight->Cl;
                else if (reg.name == "Ol") g.f = runningLight->Ol;
            }
            g.type = reg.type;
            v = g;
            continue;
        }
        if (reg.type.base == BaseType::String) {
            v.varying = false;
            v.s = AllocStrings(size_t(len));
            for (int e = 0; e < len; ++e) v.s[e] = e < int(reg.value.strings.size()) ? reg.value.strings[size_t(e)] : "";
            continue;
        }
        int comps = reg.type.Components();
        if (reg.type.base == BaseType::Bool) comps = 1;
        bool varying = reg.varying && reg.kind != RegisterKind::Constant;
        v.varying = varying;
        v.compStride = varying ? n_ : 1;
        v.pointStride = varying ? 1 : 0;
        size_t size = size_t(comps * len) * (varying ? size_t(n_) : 1);
        v.f = AllocFloats(size);
        if (!reg.value.floats.empty()) {
            for (int k2 = 0; k2 < comps * len; ++k2) {
                float x = k2 < int(reg.value.floats.size()) ? reg.value.floats[size_t(k2)] : 0.0f;
                if (varying) std::fill(v.f + size_t(k2) * size_t(n_), v.f + size_t(k2 + 1) * size_t(n_), x);
                else v.f[k2] = x;
            }
        } else if (reg.kind != RegisterKind::Temporary) {
            std::memset(v.f, 0, size * sizeof(float));
        }
    }
    return &rec;
}

bool ShadingGrid::RunSimd(const ShaderInstance& inst, std::string* error) {
    const Shader& sh = *inst.shader;
    const Program& prog = sh.program();
    RunRecord* recp = BindRun(inst, error);
    if (!recp) return false;
    RunRecord& rec = *recp;
    Exec ex(*this, sh, inst, rec);
    ex.profile = options.profile ? &options.profile->For(prog) : nullptr;
    std::chrono::steady_clock::time_point started;
    if (ex.profile) {
        ++ex.profile->runs;
        ex.profile->points += uint64_t(n_);
        started = std::chrono::steady_clock::now();
    }
    const uint64_t nestedBefore = nestedNanoseconds;
    ex.fullMask = ex.masks.Alloc(n_);
    std::memset(ex.fullMask, 1, size_t(n_));
    Frame root;
    root.kind = Frame::Fn;
    root.mask = ex.fullMask;
    root.count = n_;
    ex.frames.push_back(root);
    ex.mask = ex.fullMask;
    ex.count = n_;
    ex.light = runningLight;
    runningLight = nullptr;
    ++depth;
    // Parameters: instance values, else the defaults' code.
    for (const slvm::Parameter& p : prog.parameters) {
        const Register& reg = prog.registers[size_t(p.reg)];
        ValueView& v = rec.regs[size_t(p.reg)];
        const ParamValue* pv = inst.Find(reg.name);
        if (!pv) {
            if (p.initEnd > p.initBegin) ex.Execute(p.initBegin, p.initEnd);
            continue;
        }
        int len = reg.type.arrayLen > 0 ? reg.type.arrayLen : 1;
        if (reg.type.base == BaseType::String) {
            for (int e = 0; e < len && e < int(pv->strings.size()); ++e) v.s[e] = pv->strings[size_t(e)];
            continue;
        }
        int planes = reg.type.Components() * len;
        const auto& f = pv->floats;
        for (int k = 0; k < planes; ++k) {
            if (v.varying && f.size() == size_t(planes) * size_t(n_)) {
                std::memcpy(v.f + size_t(k) * size_t(n_), f.data() + size_t(k) * size_t(n_), size_t(n_) * sizeof(float));
                continue;
            }
            // One value (a single float fills every component).
            float x = f.empty() ? 0.0f : (f.size() == 1 ? f[0] : (size_t(k) < f.size() ? f[size_t(k)] : 0.0f));
            if (reg.type.Is(BaseType::Matrix) && f.size() == 1) x = (k % 5 == 0) ? f[0] : 0.0f;
            if (v.varying) std::fill(v.f + size_t(k) * size_t(n_), v.f + size_t(k + 1) * size_t(n_), x);
            else v.f[k] = x;
        }
    }
    ex.Execute(prog.bodyBegin, int(prog.code.size()));
    --depth;
    if (ex.profile) {
        // This run, with what it nested, is nested time of the caller's instruction.
        auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - started);
        nestedNanoseconds = nestedBefore + uint64_t(ns.count());
    }
    return true;
}

} // namespace slvm::vm

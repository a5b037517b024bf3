#pragma once
// A grid of shading points and the interpreter that runs shaders over it.
// The grid holds the global variables (structure of arrays: a varying
// triple is three planes of Size() floats), the light results cached for
// the grid, and the register storage of every shader run on it (kept until
// the next Begin so message passing and output reads work).

#include "slvm/vm/profile.h"
#include "slvm/vm/renderer_services.h"
#include "slvm/vm/shader.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace slvm::vm {

struct RunRecord;
struct LightResult;
class MaskPool;

/// A typed view of a value held by the grid: numeric storage with strides,
/// or strings. Element e, component c, point i is at
/// f[(e * comps + c) * compStride + i * pointStride].
struct ValueView {
    Type type;
    bool varying = false;
    float* f = nullptr;
    std::string* s = nullptr;
    int compStride = 1;
    int pointStride = 0;
    /// Component c of element e at point i.
    float At(int i, int c = 0, int e = 0) const {
        return f[(e * type.Components() + c) * compStride + i * pointStride];
    }
};

/// Options of a grid.
struct GridOptions {
    bool scalarReference = false; ///< run point by point on one-point grids (reference path)
    Profile* profile = nullptr;   ///< count per instruction when set
    bool flipNormals = false;     ///< calculatenormal flips Du(P)^Dv(P) (orientation)
    uint32_t seed = 0;            ///< seed of random()
};

/// Shading points of one grid, and the interpreter over them.
class ShadingGrid {
public:
    /// A grid talking to services (which must outlive it).
    explicit ShadingGrid(RendererServices& services);
    ~ShadingGrid();
    ShadingGrid(const ShadingGrid&) = delete;
    ShadingGrid& operator=(const ShadingGrid&) = delete;

    /// Starts a new grid of nu x nv vertices (u fastest): forgets globals,
    /// lights and runs; storage is reused.
    void Begin(int nu, int nv);
    /// Number of points.
    int Size() const { return n_; }
    /// Vertices in u.
    int Nu() const { return nu_; }
    /// Vertices in v.
    int Nv() const { return nv_; }
    /// Options (set before running).
    GridOptions options;
    /// The services.
    RendererServices& services() { return services_; }

    /// Storage of a global variable (created zero-filled on first use):
    /// component planes of Size() floats, or one value for the uniform
    /// globals E, time, dtime and ncomps. nullptr for an unknown name.
    float* Global(std::string_view name);
    /// True when the global has been created on this grid.
    bool HasGlobal(std::string_view name) const;
    /// A view of a global; type Error when unknown.
    ValueView GlobalView(std::string_view name);
    /// The plane of du (axis 0) or dv (axis 1) when the grid has it, else
    /// nullptr: HasGlobal and Global of that name, looked up once per grid
    /// (derivatives read it at every point).
    const float* SpacingPlane(int axis);

    /// The shaders bound to the primitive, for message passing and
    /// shadername(); lights are run on first use by a surface.
    void SetSurface(const ShaderInstance* s) { surface_ = s; }
    void SetDisplacement(const ShaderInstance* s) { displacement_ = s; }
    void SetAtmosphere(const ShaderInstance* s) { atmosphere_ = s; }
    void SetLights(std::vector<const ShaderInstance*> lights);

    /// Runs a shader over the whole grid; false (and a message) on failure.
    bool Run(const ShaderInstance& inst, std::string* error = nullptr);
    /// Runs every light now (normally done lazily by the first illuminance,
    /// ambient(), diffuse()...).
    void RunLights();
    /// Number of lights evaluated on this grid.
    size_t LightCount() const;
    /// L, Cl or Ol as light k left them (L from the light towards the
    /// surface); type Error for another name or k out of range.
    ValueView LightGlobal(size_t k, std::string_view name) const;
    /// A view of a parameter (or output parameter) of inst after it ran on
    /// this grid; type Error when unknown or not run.
    ValueView Parameter(const ShaderInstance& inst, std::string_view name);

    // ---- used by the interpreter and the built-ins ----
    /// The cached result of light k (after RunLights).
    const LightResult& Light(size_t k) const;
    /// Float storage from the grid's arena (valid until Begin).
    float* AllocFloats(size_t count);
    /// String storage from the grid's arena.
    std::string* AllocStrings(size_t count);
    /// The record of the run of inst, or nullptr.
    RunRecord* FindRun(const ShaderInstance* inst);
    /// The instance bound for a shader role name ("surface", "displacement",
    /// "atmosphere"), or nullptr.
    const ShaderInstance* Bound(std::string_view role) const;
    /// Warns once per distinct message.
    void WarnOnce(const std::string& message);
    /// Index offset of the points of this grid within a larger one (scalar reference mode).
    int pointBase = 0;
    /// The light record visible inside an illuminance loop (lightsource()).
    const LightResult* currentLight = nullptr;
    /// Nesting level of interpreter runs (a light run inside a surface run).
    int depth = 0;
    /// Profiling: time of the profiled runs nested in the instruction being
    /// timed (a light run inside an illuminance), which the instruction's own
    /// time leaves out: each shader's times are its own code's.
    uint64_t nestedNanoseconds = 0;
    /// The mask pool for a run at nesting level d (reused across grids).
    MaskPool& MaskPoolAt(int d);
    /// The light whose shader is running (its illuminate/solar record lit points).
    LightResult* runningLight = nullptr;

private:
    bool RunScalar(const ShaderInstance& inst, std::string* error);
    /// A run record of inst with storage for every register (globals bound,
    /// constants set); nullptr (and a message) on an unknown global.
    RunRecord* BindRun(const ShaderInstance& inst, std::string* error);
    bool RunSimd(const ShaderInstance& inst, std::string* error);

    RendererServices& services_;
    int nu_ = 0, nv_ = 0, n_ = 0;
    struct GlobalBuffer {
        std::string name;
        float* data = nullptr;
        int comps = 0;
        bool varying = true;
    };
    std::vector<GlobalBuffer> globals_;
    const float* spacing_[2] = {nullptr, nullptr};
    bool spacingKnown_[2] = {false, false};  // reset when a global is created or the grid begins
    struct Block {
        std::unique_ptr<float[]> data;
        size_t size = 0;
    };
    std::vector<Block> blocks_;
    size_t blockIndex_ = 0, blockUsed_ = 0;
    std::vector<std::pair<std::unique_ptr<std::string[]>, size_t>> stringBlocks_;
    size_t stringBlocksUsed_ = 0;
    std::unique_ptr<ShadingGrid> scalarChild_;
    std::vector<std::unique_ptr<MaskPool>> maskPools_; // one per run nesting level, reused
    std::vector<std::unique_ptr<RunRecord>> runs_;
    size_t runsUsed_ = 0;
    std::vector<const ShaderInstance*> lightInstances_;
    std::vector<std::unique_ptr<LightResult>> lights_;
    bool lightsDone_ = false;
    const ShaderInstance* surface_ = nullptr;
    const ShaderInstance* displacement_ = nullptr;
    const ShaderInstance* atmosphere_ = nullptr;
    std::vector<std::string> warned_;
};

} // namespace slvm::vm

#include "reyes/pipeline/pipeline.h"

#include <sys/resource.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/task_arena.h>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

#include <glm/geometric.hpp>

#include "hider/hider.h"
#include "primitives/parametric.h"
#include "primitives/primitive.h"
#include "reyes/pipeline/aov.h"
#include "reyes/pipeline/dicing.h"
#include "reyes/pipeline/frame_setup.h"
#include "reyes/pipeline/grid_cull.h"
#include "reyes/pipeline/piece.h"
#include "reyes/pipeline/shade.h"
#include "reyes/pipeline/shading.h"

namespace reyes {
namespace {

// At most this many roots are planned at once (Renderer::Geometry): their
// leaves are held together until the plans end.
constexpr size_t kParallelPlans = 64;


using Clock = std::chrono::steady_clock;

/// Forwards diagnostics from any thread to a sink, one at a time.
/// Drops every diagnostic.
class SilentSink : public rib::DiagnosticSink {
 protected:
  void Report(rib::Severity, const rib::Location&, const std::string&) override {}
};

class LockedSink : public rib::DiagnosticSink {
 public:
  explicit LockedSink(rib::DiagnosticSink& target) : target_(target) {}

 protected:
  void Report(rib::Severity severity, const rib::Location& loc, const std::string& message) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (severity == rib::Severity::Error) target_.Error(loc, message);
    else target_.Warning(loc, message);
  }

 private:
  rib::DiagnosticSink& target_;
  std::mutex mutex_;
};

/// A piece split as far as it goes, with its dice rates: it waits in the
/// ready list of a bucket of its range, whose hide step dices and shades it
/// there unless that bucket's opaque depth hides it, and then passes it on.
struct ReadyPiece {
  Piece piece;
  uint64_t id = 0;  ///< job number: the order of the geometry step (same for any thread count)
  int nu = 1, nv = 1;
  BucketRange range;  ///< the buckets it may reach (those before its geometry bucket excluded)
  float zmin = 0.0f;  ///< nearest camera-space depth of its widened bound, a rounding error nearer
  float x0 = 0.0f, y0 = 0.0f, x1 = 0.0f, y1 = 0.0f;  ///< raster bound of the widened bound, a little wider
  bool occludable = false;  ///< false for pieces spanning the eye plane (no raster bound)
};

/// A diced and shaded piece, ready for the buckets it overlaps.
struct ShadedPiece {
  /// What the buckets sample: the grid, or its kept runs when micropolygons
  /// are left out; empty when there is nothing to show (backfacing, failed).
  std::vector<std::shared_ptr<const hider::ShadedGridStorage>> grids;
  BucketRange actual;  ///< the buckets its projected vertices reach
};

/// Per-bucket state.
struct BucketSlot {
  std::vector<Piece> queue;  ///< pieces whose raster bound starts here (geometry step only)
  std::mutex mutex;          ///< guards grids and ready
  std::vector<std::pair<uint64_t, std::shared_ptr<const hider::ShadedGridStorage>>> grids;
  std::vector<ReadyPiece> ready;  ///< pieces to dice here unless occluded
  /// Geometry step not run yet + pieces and grids that may still be handed to it.
  std::atomic<int> pending{1};
  bool hidden = false;  ///< guarded by the scheduler mutex
};

/// Adds a duration to an atomic nanosecond counter.
void AddTime(std::atomic<int64_t>& counter, Clock::time_point since) {
  counter += std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - since).count();
}

/// The primitive of the lowest-numbered job that met a problem: the place a
/// once-per-render warning names, the same for any thread count.
class FirstJob {
 public:
  void Note(uint64_t job, const rib::Location& loc) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (job < job_) {
      job_ = job;
      loc_ = loc;
    }
  }
  const rib::Location& Loc() const { return loc_; }

 private:
  std::mutex mutex_;
  uint64_t job_ = UINT64_MAX;
  rib::Location loc_;
};

/// One render: the scheduler and its shared state.
class Renderer {
 public:
  Renderer(const Scene& scene, const RenderSettings& settings, rib::DiagnosticSink& sink,
           hider::Hider& hider, std::unique_ptr<ShaderLibrary> library)
      : scene_(scene),
        settings_(settings),
        sink_(sink),
        hider_(hider),
        frame_(hider.GetFrame()),
        rasterFromCamera_(scene.spaces.RasterFromCamera()),
        perspective_(scene.options.projection == ProjectionKind::Perspective),
        library_(std::move(library)) {
    const Options& o = scene.options;
    const double nearClip = std::max(static_cast<double>(o.nearClip), 1e-10);
    eyeEpsilon_ = std::min(nearClip, 1e-4);
    bucketSize_ = frame_.Options().bucketSize;
    bucketsX_ = frame_.BucketsX();
    bucketsY_ = frame_.BucketsY();
    marginX_ = frame_.Filter().MarginX();
    marginY_ = frame_.Filter().MarginY();
    const hider::PixelRect& crop = frame_.CropPixels();
    cropX0_ = crop.x0;
    cropY0_ = crop.y0;
    DiceScreen screen;
    screen.rasterFromCamera = rasterFromCamera_;
    screen.perspective = perspective_;
    screen.nearClip = nearClip;
    screen.farClip = o.farClip;
    screen.eyeEpsilon = eyeEpsilon_;
    screen.regionX0 = crop.x0 - marginX_ - 1.0;
    screen.regionY0 = crop.y0 - marginY_ - 1.0;
    screen.regionX1 = crop.x1 + marginX_ + 1.0;
    screen.regionY1 = crop.y1 + marginY_ + 1.0;
    screen.imageX0 = -marginX_ - 1.0;
    screen.imageY0 = -marginY_ - 1.0;
    screen.imageX1 = o.xResolution + marginX_ + 1.0;
    screen.imageY1 = o.yResolution + marginY_ + 1.0;
    screen.maxEdge = 2.0 * (o.xResolution + o.yResolution);
    screen.imagePixels = double(o.xResolution) * double(o.yResolution);
    screen.gridSize = std::max(1, o.GridSize());
    screen.clippingPlanes = o.clippingPlanes;
    screen.lensX = frame_.Options().lensX;
    screen.lensY = frame_.Options().lensY;
    screen.invFocus = frame_.Options().invFocalDistance;
    dicer_ = std::make_unique<Dicer>(std::move(screen), counts_);
    threads_ = tbb::this_task_arena::max_concurrency();
    window_ = bucketsX_ + 2 * threads_ + 2;
    slots_ = std::make_unique<BucketSlot[]>(static_cast<size_t>(bucketsX_) * bucketsY_ + 1);
  }

  /// Renders every bucket; false if a task failed (the displays are then aborted).
  bool Run(RenderStats* stats);

 private:
  void Prepare();
  /// Says how each area light is approximated and how much geometry it registered.
  void ReportAreaLights();
  /// Motion blur: the primitive's keys across the shutter (RecordInfo::
  /// keyTimes, keyFromOpen) when its transform moves while the shutter is
  /// open; atOpen is its transform at shutter open.
  void SetMotion(const Primitive& rec, const Matrix4& atOpen, RecordInfo& info);
  /// Deformation blur: P of each of the piece's keys (Piece::keys) diced at
  /// nu x nv like the piece (its plan's lattice too), at index j + 1; empty
  /// (counted) when a key dices otherwise.
  std::vector<std::vector<float>> DiceKeys(Piece& piece, int nu, int nv, const Grid& grid);
  /// After shading: the grid's camera-space P at each motion key of its
  /// record (RecordInfo::keyTimes; key 0 is grid.P), from the deformation
  /// keys (displaced like the grid, seams snapped; grid.P becomes the
  /// position at shutter open) or the moving transform; empty when it
  /// stands still.
  std::vector<std::vector<float>> MotionPositions(const Piece& piece, const std::vector<float>& undisplaced,
                                                  std::vector<std::vector<float>>& deformP, Grid& grid) const;
  /// Finds and binds the SL shaders of a scene primitive (Prepare only).
  void BindShaders(const Primitive& rec, RecordInfo& info);
  void StartGeometryLocked();
  void Geometry(int k);
  void Process(Piece piece, int k, std::vector<Piece>& stack);
  /// Process for a piece that dices at a size of its own (Primitive::FixedDice: a chunk of points).
  void ProcessFixed(Piece piece, const Bound3& b, bool spansEye, int nu, int nv, int k);
  /// Gives a piece its job number and rates and puts it in bucket k's ready list.
  void MakeReady(Piece piece, int nu, int nv, const BucketRange& range, const Bound3& b, double x0, double y0,
                 double x1, double y1, int k);
  /// A piece still spanning the eye plane, diced whole: its range becomes
  /// every bucket (its projection has no bound). False, counted as culled,
  /// when there is no bucket.
  bool ClipAtEye(Piece& piece, BucketRange* range);
  /// True when Process would plan the piece (not culled, not diced at a
  /// fixed rate, and Dicer::Plans).
  bool WouldPlan(const Piece& piece) const;
  /// A piece in front of the eye plane: its raster bound and bucket range.
  /// False when it is culled (off screen, counted) or queued at its first
  /// bucket, later than k (then `piece` is moved from).
  bool Place(Piece& piece, const Bound3& b, int k, BucketRange* range, double* x0, double* y0, double* x1, double* y1);
  BucketRange RangeOf(double x0, double y0, double x1, double y1) const;
  /// The same range in the whole image's bucket grid (buckets from pixel
  /// 0, 0, whatever the crop): what dicing decisions count, so that a tile
  /// of a farm render dices as the whole render does.
  BucketRange WholeImageRangeOf(double x0, double y0, double x1, double y1) const;
  /// Dices, displaces, shades and projects a piece (thread-safe).
  ShadedPiece DiceShade(ReadyPiece& ready);
  /// Hands a shaded piece to the buckets of its range after bucket k and
  /// releases them.
  void Attach(uint64_t id, const ShadedPiece& shaded, const BucketRange& range, int k);
  /// Moves a piece occluded in bucket k to the next bucket of its range, or
  /// culls it when there is none.
  void Defer(ReadyPiece& ready, int k);
  /// The first bucket of `range` after k in scan order, -1 when none.
  int NextInRange(const BucketRange& range, int k) const;
  /// The shaded grid, counted in held_ (and peakHeld_) until its last bucket releases it.
  std::shared_ptr<const hider::ShadedGridStorage> Held(std::shared_ptr<const hider::ShadedGridStorage> grid);
  void Release(int k);
  void Hide(int k);
  /// Records the exception being handled (the first one wins) and stops the render; call from a catch block.
  void Fail();

  const Scene& scene_;
  const RenderSettings& settings_;
  LockedSink sink_;
  hider::Hider& hider_;
  const hider::Frame& frame_;
  Matrix4 rasterFromCamera_;
  bool perspective_;
  double eyeEpsilon_ = 1e-10;
  int bucketSize_ = 16, bucketsX_ = 0, bucketsY_ = 0, marginX_ = 0, marginY_ = 0;
  double cropX0_ = 0, cropY0_ = 0;
  int window_ = 8;
  int threads_ = 1;

  std::vector<RecordInfo> records_;
  std::unique_ptr<BucketSlot[]> slots_;
  DiceCounters counts_;
  std::unique_ptr<Dicer> dicer_;  // geometry step only
  uint64_t nextJob_ = 0;  // geometry step only

  tbb::task_group tasks_;
  tbb::enumerable_thread_specific<std::unique_ptr<hider::Bucket>> buckets_;
  tbb::enumerable_thread_specific<Grid> grids_;
  std::unique_ptr<ShaderLibrary> library_;
  std::unique_ptr<OnceReporter> report_;
  std::unique_ptr<slvm::texture::TextureSystem> textures_;  // the maps of this render
  std::vector<std::unique_ptr<slvm::vm::ShaderInstance>> lightInstances_;  // per Scene::lights, null: none
  tbb::enumerable_thread_specific<std::unique_ptr<GridShader>> gridShaders_;
  tbb::enumerable_thread_specific<slvm::vm::Profile> profiles_;  // --profile: one per thread
  std::mutex schedule_;  // guards the fields below
  int nextGeometry_ = 0;
  bool geometryRunning_ = false;
  int lowestUnhidden_ = 0;
  int lastProgress_ = -1;
  std::mutex blockMutex_;
  std::mutex failureMutex_;
  std::exception_ptr failure_;
  FirstJob firstNonFinite_, firstViolation_;
  std::atomic<bool> failed_{false};
  std::atomic<bool> cancelled_{false};

  std::atomic<uint64_t> primitives_{0}, eyeClipped_{0},
      gridCount_{0}, micropolygons_{0}, shadedPoints_{0}, violations_{0}, delivered_{0}, occluded_{0},
      nonFinitePoints_{0}, nonFiniteMicropolygons_{0};
  /// Micropolygons of grids wholly in front of the eye, and what their
  /// raster area calls for at the shading rate (in 1/1024 micropolygons).
  std::atomic<uint64_t> measuredMicropolygons_{0}, calledFor1024_{0};
  std::atomic<int64_t> boundNs_{0}, diceNs_{0}, shadeNs_{0}, hideNs_{0};
  std::atomic<int64_t> held_{0}, peakHeld_{0};  // micropolygons in shaded grids not yet released
};

void Renderer::Prepare() {
  const Scene& scene = scene_;
  records_.resize(scene.primitives.size());
  report_ = std::make_unique<OnceReporter>(sink_);
  if (!library_) library_ = std::make_unique<ShaderLibrary>(scene.options, sink_);
  // OpenImageIO is loaded when the first map file is opened; if it cannot
  // be, the render says so once and every map reads as missing.
  textures_ = std::make_unique<slvm::texture::TextureSystem>(
      scene.options.SearchPath("texture"),
      [this](const std::string& message) { report_->Error(scene_.worldBegin, message); });
  lightInstances_.resize(scene.lights.size());
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& light = scene.lights[i];
    std::shared_ptr<const slvm::vm::Shader> s = library_->Find(light.shader.name, light.shader.loc);
    if (s && s->program().type != slvm::ShaderType::Light) {
      report_->Error(light.shader.loc, "shader \"" + light.shader.name + "\" is not a light shader");
      s = nullptr;
    }
    if (s) lightInstances_[i] = std::make_unique<slvm::vm::ShaderInstance>(MakeInstance(s, light.shader, *report_));
  }
  ReportAreaLights();
  for (size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& rec = scene.primitives[i];
    const Attributes& a = *rec.attributes;
    RecordInfo& info = records_[i];
    info.record = &rec;
    info.shadingRate = a.shadingRate > 1e-6f ? a.shadingRate : 1e-6;
    info.matte = a.matte;
    info.oneSided = a.sides == 1;
    info.binaryDice = a.DiceBinary();
    info.motionFactor = std::max(0.0f, a.MotionFactor());
    info.focusFactor = std::max(0.0f, a.FocusFactor());
    info.interpolation = a.shadingInterpolation == ShadingInterpolation::Smooth
                             ? hider::ShadingInterpolation::Smooth
                             : hider::ShadingInterpolation::Constant;
    info.surface = a.surface && a.surface->name == "constant" ? FallbackSurface::Constant
                                                              : FallbackSurface::Facing;
    info.fields = FallbackShadingFields();
    if (info.oneSided) info.fields.Add(GridField::Ng);
    // Diced and shaded where the primitive is at shutter open.
    const Matrix4 cameraFromObject = rec.cameraFromObject.At(scene.options.ShutterOpen());
    SetMotion(rec, cameraFromObject, info);
    const bool deforming = !info.keyBlend.empty();
    BindShaders(rec, info);
    AddAovFields(frame_.Options().aovs, info.fields);
    DisplacementBound db = a.GetDisplacementBound();
    if (db.sphere > 0.0f) {
      LocalSpaces local;
      local.cameraFromObject = cameraFromObject;
      local.cameraFromShader = a.displacement ? a.displacement->cameraFromShader : cameraFromObject;
      local.scoped = a.scopedSpaces.get();
      std::optional<Matrix4> m = scene.spaces.CameraFrom(db.coordinateSystem, local);
      if (!m) {
        sink_.Warning(rec.Loc(), "displacementbound: unknown coordinate system \"" +
                                     db.coordinateSystem + "\"; using object space");
        m = cameraFromObject;
      }
      info.displacementRadius = db.sphere * MaxStretch(*m);
    }

    primitives::PrimitiveSetup setup;
    // A deforming primitive's keys stand where the transform is at their
    // own times (its first key where the first time is).
    setup.cameraFromObject = deforming ? rec.cameraFromObject.At(rec.times.front()) : cameraFromObject;
    setup.uBasis = a.uBasis.matrix;
    setup.vBasis = a.vBasis.matrix;
    setup.uStep = a.uBasis.step;
    setup.vStep = a.vBasis.step;
    setup.flipNormals = FlipsCameraSpaceNormals(a, cameraFromObject);
    setup.textureCoordinates = a.textureCoordinates;
    setup.color = a.color;
    setup.opacity = a.opacity;
    setup.name = a.Identifier();
    setup.orthographic = !perspective_;
    setup.trimCurves = a.trimCurves;
    setup.trimKeepsInside = a.user.String("trimcurve", "sense", "inside") != "outside";
    setup.keepPointOrder = deforming;
    info.shading.flipNormals = setup.flipNormals;
    std::unique_ptr<primitives::Primitive> prim =
        primitives::CreatePrimitive(rec.Request(), setup, sink_);
    if (!prim) continue;
    ++primitives_;
    Piece piece;
    piece.prim = std::move(prim);
    piece.info = &info;
    if (deforming) {
      // The later keys, made quietly (the first reported what their requests share).
      SilentSink quiet;
      for (size_t j = 1; j < rec.keys.size(); ++j) {
        primitives::PrimitiveSetup at = setup;
        at.cameraFromObject = rec.cameraFromObject.At(rec.times[j]);
        std::unique_ptr<primitives::Primitive> key = primitives::CreatePrimitive(*rec.keys[j], at, quiet);
        if (!key) {
          report_->Warning(rec.keys[j]->loc, "this motion key makes no geometry: the primitive is not blurred");
          piece.keys.clear();
          info.keyTimes.clear();
          info.keyBlend.clear();
          break;
        }
        piece.keys.push_back(std::move(key));
      }
    }
    // Every primitive starts at bucket 0, whose geometry step culls it or
    // moves it to the bucket where its raster bound starts.
    slots_[0].queue.push_back(std::move(piece));
  }
}

void Renderer::SetMotion(const Primitive& rec, const Matrix4& atOpen, RecordInfo& info) {
  const Options& o = scene_.options;
  const MovingTransform& moving = rec.cameraFromObject;
  const double open = o.ShutterOpen(), close = o.ShutterClose();
  if (!(close > open)) return;
  if (rec.IsDeforming() && rec.times.size() == rec.keys.size()) {
    // Keys at open, at each motion time inside the shutter and at close,
    // each a blend of the deformation keys either side.
    std::vector<double> times{open};
    for (float t : rec.times)
      if (t > open && t < close) times.push_back(t);
    times.push_back(close);
    for (double t : times) {
      size_t j = 0;
      while (j + 2 < rec.times.size() && t >= rec.times[j + 1]) ++j;
      const double span = double(rec.times[j + 1]) - double(rec.times[j]);
      const double w = span > 0.0 ? std::clamp((t - double(rec.times[j])) / span, 0.0, 1.0) : 0.0;
      info.keyTimes.push_back(static_cast<float>((t - open) / (close - open)));
      info.keyBlend.emplace_back(int(j), static_cast<float>(w));
    }
    info.keyTimes.front() = 0.0f;
    info.keyTimes.back() = 1.0f;
    info.deformTimes = rec.times;
    return;
  }
  if (!moving.IsMoving()) return;
  Matrix4 openFromCamera;
  if (!atOpen.Invert(&openFromCamera)) {
    report_->Warning(rec.Loc(), "the transform at shutter open is singular: no motion blur for this primitive");
    return;
  }
  // Keys at shutter open, at each motion time inside the shutter, and at
  // shutter close: between them every point moves linearly.
  std::vector<double> times{open};
  for (float t : moving.times)
    if (t > open && t < close) times.push_back(t);
  times.push_back(close);
  bool moves = false;
  for (double t : times) {
    const Matrix4 at = moving.At(t);
    moves = moves || !(at == atOpen);
    info.keyTimes.push_back(static_cast<float>((t - open) / (close - open)));
    info.keyFromOpen.push_back(openFromCamera * at);
  }
  info.keyTimes.front() = 0.0f;
  info.keyTimes.back() = 1.0f;
  info.keyFromOpen.front() = Matrix4();
  if (!moves) {
    info.keyTimes.clear();
    info.keyFromOpen.clear();
  }
}

void Renderer::ReportAreaLights() {
  const Scene& scene = scene_;
  std::vector<int> geometry(scene.lights.size(), 0);
  for (const Primitive& rec : scene.primitives) {
    const int index = rec.attributes->areaLight;
    if (index >= 0 && static_cast<size_t>(index) < geometry.size()) ++geometry[static_cast<size_t>(index)];
  }
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& light = scene.lights[i];
    if (!light.isArea) continue;
    sink_.Warning(light.shader.loc,
                  "AreaLightSource \"" + light.shader.name + "\" (handle " + light.handle +
                      "): shaded as a light placed by its transform (its illuminate position in shader "
                      "space), not integrated over its surface; its " + std::to_string(geometry[i]) +
                      " primitive(s) render as ordinary geometry");
  }
}

void Renderer::BindShaders(const Primitive& rec, RecordInfo& info) {
  const Attributes& a = *rec.attributes;
  PrimitiveShading& ps = info.shading;
  ps.cameraFromObject = rec.cameraFromObject.At(scene_.options.ShutterOpen());
  ps.scoped = a.scopedSpaces.get();
  ps.time = static_cast<float>(scene_.options.ShutterOpen());
  if (!info.keyFromOpen.empty()) {
    ps.dtime = static_cast<float>(scene_.options.ShutterClose() - scene_.options.ShutterOpen());
    ps.closeFromOpen = info.keyFromOpen.back();
  }
  ps.attributes = &a;
  auto bind = [&](const ShaderBinding& b, slvm::ShaderType type) -> const slvm::vm::ShaderInstance* {
    std::shared_ptr<const slvm::vm::Shader> s = library_->Find(b.name, b.loc);
    if (!s) return nullptr;
    if (s->program().type != type) {
      report_->Error(b.loc, "shader \"" + b.name + "\" is a " +
                                std::string(slvm::ShaderTypeName(s->program().type)) + " shader, not a " +
                                std::string(slvm::ShaderTypeName(type)) + " shader; it is ignored");
      return nullptr;
    }
    ps.owned.push_back(std::make_unique<slvm::vm::ShaderInstance>(MakeInstance(s, b, *report_)));
    return ps.owned.back().get();
  };
  if (a.surface) {
    ps.surface = bind(*a.surface, slvm::ShaderType::Surface);
  } else {
    ShaderBinding def;  // RI: the renderer's default surface when none is bound
    def.name = "defaultsurface";
    def.cameraFromShader = ps.cameraFromObject;
    def.loc = rec.Loc();
    ps.surface = bind(def, slvm::ShaderType::Surface);
  }
  if (a.displacement) ps.displacement = bind(*a.displacement, slvm::ShaderType::Displacement);
  if (a.atmosphere && ps.surface) ps.atmosphere = bind(*a.atmosphere, slvm::ShaderType::Volume);
  if (ps.surface)
    for (int index : a.lights)
      if (index >= 0 && static_cast<size_t>(index) < lightInstances_.size() && lightInstances_[index])
        ps.lights.push_back(lightInstances_[static_cast<size_t>(index)].get());
  info.runShaders = ps.surface || ps.displacement;
  if (info.runShaders) ps.AddFields(info.fields);
}

namespace {

// The buckets (of size b, nx by ny from raster origin ox, oy) that the raster
// bound [x0, x1] x [y0, y1] widened by the filter margin reaches.
BucketRange BucketsReached(double x0, double y0, double x1, double y1, double ox, double oy, int nx, int ny,
                           double b, int marginX, int marginY) {
  BucketRange r;
  if (!(x1 >= x0) || !(y1 >= y0) || nx == 0 || ny == 0) return r;
  auto clampIndex = [](double v, int n) {
    if (v < 0.0) return -1;
    if (v > n) return n;
    return static_cast<int>(v);
  };
  r.bx0 = std::max(0, clampIndex(std::floor((x0 - ox - marginX) / b), nx));
  r.by0 = std::max(0, clampIndex(std::floor((y0 - oy - marginY) / b), ny));
  r.bx1 = std::min(nx - 1, clampIndex(std::floor((x1 - ox + marginX) / b), nx));
  r.by1 = std::min(ny - 1, clampIndex(std::floor((y1 - oy + marginY) / b), ny));
  return r;
}

}  // namespace

BucketRange Renderer::RangeOf(double x0, double y0, double x1, double y1) const {
  return BucketsReached(x0, y0, x1, y1, cropX0_, cropY0_, bucketsX_, bucketsY_, bucketSize_, marginX_, marginY_);
}

BucketRange Renderer::WholeImageRangeOf(double x0, double y0, double x1, double y1) const {
  const hider::FrameOptions& f = frame_.Options();
  const int nx = (f.xResolution + bucketSize_ - 1) / bucketSize_, ny = (f.yResolution + bucketSize_ - 1) / bucketSize_;
  return BucketsReached(x0, y0, x1, y1, 0.0, 0.0, nx, ny, bucketSize_, marginX_, marginY_);
}

bool Renderer::Place(Piece& piece, const Bound3& b, int k, BucketRange* range, double* x0, double* y0, double* x1,
                     double* y1) {
  if (!dicer_->RasterBound(b, x0, y0, x1, y1)) {
    ++counts_.culled;
    return false;
  }
  *range = RangeOf(*x0, *y0, *x1, *y1);
  if (range->Empty()) {
    ++counts_.culled;
    return false;
  }
  const int first = range->by0 * bucketsX_ + range->bx0;
  if (first > k) {
    slots_[first].queue.push_back(std::move(piece));
    return false;
  }
  return true;
}

bool Renderer::ClipAtEye(Piece& piece, BucketRange* range) {
  ++eyeClipped_;
  piece.spansEye = true;
  range->bx0 = 0;
  range->by0 = 0;
  range->bx1 = bucketsX_ - 1;
  range->by1 = bucketsY_ - 1;
  if (!range->Empty()) return true;
  ++counts_.culled;
  return false;
}

bool Renderer::WouldPlan(const Piece& piece) const {
  // A leaf of a plan (most pieces here) or a mesh never is: that first,
  // before the bound. Then Process's tests before Prepare, and Prepare's.
  if (piece.plan || !piece.prim->Diceable()) return false;
  const Bound3 b = dicer_->WidenedBound(piece);
  if (dicer_->Culled(b)) return false;
  int nu = 0, nv = 0;
  if (piece.prim->FixedDice(&nu, &nv)) return false;
  return dicer_->Plans(piece, dicer_->SpansEye(b));
}

void Renderer::Process(Piece piece, int k, std::vector<Piece>& stack) {
  const Bound3 b = dicer_->WidenedBound(piece);
  if (dicer_->Culled(b)) {
    ++counts_.culled;
    return;
  }
  const bool spansEye = dicer_->SpansEye(b);
  int fixedNu = 0, fixedNv = 0;
  if (piece.prim->Diceable() && piece.prim->FixedDice(&fixedNu, &fixedNv)) {
    ProcessFixed(std::move(piece), b, spansEye, fixedNu, fixedNv, k);
    return;
  }
  // Planned into leaves (pushed onto the stack), or measured (dicing.h).
  if (dicer_->Prepare(piece, spansEye, stack)) return;
  BucketRange range;
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  if (!spansEye && !Place(piece, b, k, &range, &x0, &y0, &x1, &y1)) return;
  // A mesh is split into its faces at its first bucket.
  if (dicer_->SplitAggregate(piece, stack)) return;
  // Still spanning after kEyeSplitLimit halvings (a surface through the eye
  // point): diced whole, and only its micropolygons in front kept. Its
  // projection has no bound: every bucket from here on may see it.
  if (spansEye && !ClipAtEye(piece, &range)) return;
  int nu = 0, nv = 0;
  // Rates counts buckets of the whole image (a piece spanning the eye: all
  // of them), never of the crop.
  const hider::FrameOptions& f = frame_.Options();
  const BucketRange whole =
      spansEye ? WholeImageRangeOf(0.0, 0.0, f.xResolution, f.yResolution) : WholeImageRangeOf(x0, y0, x1, y1);
  if (!dicer_->Rates(piece, whole, spansEye, stack, &nu, &nv)) return;
  MakeReady(std::move(piece), nu, nv, range, b, x0, y0, x1, y1, k);
}

void Renderer::ProcessFixed(Piece piece, const Bound3& b, bool spansEye, int nu, int nv, int k) {
  BucketRange range;
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  if (!spansEye) {
    if (!Place(piece, b, k, &range, &x0, &y0, &x1, &y1)) return;
  } else {
    // Diced whole; what lies behind the eye is left out (DiceShade).
    if (!ClipAtEye(piece, &range)) return;
  }
  MakeReady(std::move(piece), nu, nv, range, b, x0, y0, x1, y1, k);
}

void Renderer::MakeReady(Piece piece, int nu, int nv, const BucketRange& range, const Bound3& b, double x0,
                         double y0, double x1, double y1, int k) {
  ReadyPiece ready;
  ready.id = nextJob_++;
  ready.nu = nu;
  ready.nv = nv;
  ready.range = range;
  ready.occludable = !piece.spansEye;
  if (ready.occludable) {
    // Widened by more than the rounding of float projection and depth
    // interpolation, so that the grid's samples lie inside for certain.
    auto pad = [](double v) { return 1e-3 + 1e-5 * std::fabs(v); };
    ready.x0 = static_cast<float>(x0 - pad(x0));
    ready.y0 = static_cast<float>(y0 - pad(y0));
    ready.x1 = static_cast<float>(x1 + pad(x1));
    ready.y1 = static_cast<float>(y1 + pad(y1));
    ready.zmin = static_cast<float>(b.min.z - (1e-6 + 1e-5 * std::fabs(b.min.z)));
  }
  // Bucket k waits for this geometry step; the later buckets of the range
  // wait for the piece itself. Buckets before k have passed their geometry
  // step: never reach back to them.
  for (int by = range.by0; by <= range.by1; ++by)
    for (int bx = range.bx0; bx <= range.bx1; ++bx)
      if (by * bucketsX_ + bx > k) ++slots_[by * bucketsX_ + bx].pending;
  ready.piece = std::move(piece);
  std::lock_guard<std::mutex> lock(slots_[k].mutex);
  slots_[k].ready.push_back(std::move(ready));
}

std::vector<std::vector<float>> Renderer::DiceKeys(Piece& piece, int nu, int nv, const Grid& grid) {
  std::vector<std::vector<float>> deformP(piece.keys.size() + 1);
  Grid keyGrid;
  for (size_t j = 0; j < piece.keys.size(); ++j) {
    if (piece.plan && piece.plan->lattice)
      if (auto* surface = dynamic_cast<primitives::ParametricSurface*>(piece.keys[j].get()))
        surface->SetLattice(piece.plan->lattice);
    piece.keys[j]->Dice(nu, nv, GridFields(GridField::P), keyGrid);
    if (keyGrid.P.size() != grid.P.size()) {
      ++counts_.keysOutOfStep;
      return {};
    }
    deformP[j + 1] = std::move(keyGrid.P);
  }
  return deformP;
}

std::vector<std::vector<float>> Renderer::MotionPositions(const Piece& piece, const std::vector<float>& undisplaced,
                                                          std::vector<std::vector<float>>& deformP, Grid& grid) const {
  const RecordInfo& info = *piece.info;
  const size_t m = grid.P.size();
  std::vector<std::vector<float>> keyP;
  if (!deformP.empty() && undisplaced.size() == m) {
    // The displacement at the first key moves every key alike; seams snap
    // at every key as at the first.
    for (size_t j = 1; j < deformP.size(); ++j) {
      std::vector<float>& P = deformP[j];
      for (size_t i = 0; i < m; ++i) P[i] += grid.P[i] - undisplaced[i];
      if (piece.plan) {
        Grid key;
        key.nu = grid.nu;
        key.nv = grid.nv;
        key.P = std::move(P);
        SnapToLattice(key, *piece.plan);
        P = std::move(key.P);
      }
    }
    keyP.resize(info.keyBlend.size());
    for (size_t q = 0; q < keyP.size(); ++q) {
      const auto [j, w] = info.keyBlend[q];
      const std::vector<float>& a = j == 0 ? grid.P : deformP[size_t(j)];
      if (w == 0.0f || size_t(j) + 1 >= deformP.size()) {
        keyP[q] = a;
        continue;
      }
      const std::vector<float>& b = deformP[size_t(j) + 1];
      keyP[q].resize(m);
      for (size_t i = 0; i < m; ++i) keyP[q][i] = a[i] + w * (b[i] - a[i]);
    }
    // The grid stands where the shutter opens.
    grid.P = keyP[0];
  } else if (!info.keyFromOpen.empty()) {
    const size_t n = m / 3;
    keyP.resize(info.keyFromOpen.size());
    for (size_t q = 1; q < keyP.size(); ++q) {
      const Matrix4& t = info.keyFromOpen[q];
      keyP[q].resize(m);
      for (size_t k = 0; k < n; ++k) {
        const Vec3 p = t.TransformPoint(Vec3(grid.P[k], grid.P[n + k], grid.P[2 * n + k]));
        keyP[q][k] = static_cast<float>(p.x);
        keyP[q][n + k] = static_cast<float>(p.y);
        keyP[q][2 * n + k] = static_cast<float>(p.z);
      }
    }
  }
  return keyP;
}

ShadedPiece Renderer::DiceShade(ReadyPiece& ready) {
  ShadedPiece out;
  Piece& piece = ready.piece;
  const uint64_t id = ready.id;
  const int nu = ready.nu, nv = ready.nv;
  if (!failed_.load()) {
    std::shared_ptr<hider::ShadedGridStorage> storage;
    try {
      Grid& grid = grids_.local();
      Clock::time_point t0 = Clock::now();
      piece.prim->Dice(nu, nv, piece.info->fields, grid);
      AddTime(diceNs_, t0);
      ++gridCount_;
      // A points grid counts its points (one disk each).
      micropolygons_ += grid.points ? static_cast<uint64_t>(grid.VertexCount())
                                    : static_cast<uint64_t>(nu) * static_cast<uint64_t>(nv);
      // Deformation blur: P of the piece at its other motion times, at the
      // same parameters, and P before displacement moves it.
      std::vector<std::vector<float>> deformP;
      if (!piece.keys.empty() && !piece.info->keyBlend.empty()) deformP = DiceKeys(piece, nu, nv, grid);
      const std::vector<float> undisplaced = deformP.empty() ? std::vector<float>() : grid.P;
      Clock::time_point t1 = Clock::now();
      if (piece.info->oneSided && AllBackfacing(grid, perspective_)) {
        ++counts_.culled;
      } else {
        storage = std::make_shared<hider::ShadedGridStorage>();
        GridShader* shader = nullptr;
        if (piece.info->runShaders) {
          std::unique_ptr<GridShader>& local = gridShaders_.local();
          if (!local) {
            local = std::make_unique<GridShader>(scene_, *report_, textures_.get());
            if (settings_.profile) local->SetProfile(&profiles_.local());
          }
          shader = local.get();
          if (shader->Shade(grid, piece.info->shading, perspective_, piece.info->displacementRadius)) {
            ++violations_;
            firstViolation_.Note(id, piece.info->record->Loc());
          }
        }
        if (piece.plan) SnapToLattice(grid, *piece.plan);
        std::vector<std::vector<float>> keyP = MotionPositions(piece, undisplaced, deformP, grid);
        if (settings_.onGrid) {
          std::lock_guard<std::mutex> lock(blockMutex_);
          settings_.onGrid(grid);
        }
        float x0, y0, x1, y1;
        ProjectGrid(grid, rasterFromCamera_, *storage, &x0, &y0, &x1, &y1);
        if (piece.spansEye) FrontRasterBound(grid, *storage, eyeEpsilon_, &x0, &y0, &x1, &y1);
        if (!keyP.empty())
          ProjectMotion(grid, rasterFromCamera_, piece.info->keyTimes, keyP, perspective_, eyeEpsilon_, *storage,
                        &x0, &y0, &x1, &y1);
        if (frame_.Options().DepthOfField()) GrowByLens(frame_.Options(), *storage, eyeEpsilon_, &x0, &y0, &x1, &y1);
        if (shader && piece.info->shading.surface) shader->CopyColors(*storage);
        else ShadeFallback(grid, piece.info->surface, perspective_, *storage);
        if (!frame_.Options().aovs.empty())
          GatherAovs(frame_.Options().aovs, grid, shader, piece.info->shading, perspective_, *storage);
        shadedPoints_ += static_cast<uint64_t>(grid.VertexCount());
        storage->matte = piece.info->matte;
        storage->interpolation = piece.info->interpolation;
        if (grid.points) {
          // Disks behind the eye or with a non-finite value cover nothing.
          const uint64_t bad = DropPoints(grid, eyeEpsilon_, perspective_, *storage);
          if (bad) {
            nonFinitePoints_ += bad;
            nonFiniteMicropolygons_ += bad;
            firstNonFinite_.Note(id, piece.info->record->Loc());
          }
          out.actual = RangeOf(x0, y0, x1, y1);
          out.grids.push_back(Held(std::move(storage)));
          AddTime(shadeNs_, t1);
          piece.prim.reset();
          return out;
        }
        out.actual = RangeOf(x0, y0, x1, y1);
        if (!piece.spansEye && settings_.dicingRatio) {
          measuredMicropolygons_ += static_cast<uint64_t>(nu) * static_cast<uint64_t>(nv);
          // (A grid stretched to huge raster areas counts at most 2^62: the
          // conversion of a larger double is undefined.)
          const double calledFor = 1024.0 * RasterArea(*storage) / piece.info->shadingRate;
          calledFor1024_ += calledFor >= 0.0 ? static_cast<uint64_t>(std::min(calledFor, 0x1p62)) : 0;
        }
        DroppedMicropolygons dropped;
        if (piece.info->oneSided) DropBackfacing(grid, perspective_, dropped);
        if (piece.spansEye) DropBehindEye(grid, eyeEpsilon_, dropped);
        if (perspective_ && !storage->keyZ.empty()) {
          const std::vector<uint8_t> behind = KeysBehindEye(*storage, eyeEpsilon_);
          if (!behind.empty()) DropTouching(behind, storage->nu, storage->nv, dropped);
        }
        const uint64_t droppedBefore = dropped.count;
        if (const uint64_t bad = DropNonFinite(*storage, dropped)) {
          nonFinitePoints_ += bad;
          nonFiniteMicropolygons_ += dropped.count - droppedBefore;
          firstNonFinite_.Note(id, piece.info->record->Loc());
        }
        if (dropped.count > 0) {
          for (auto& part : KeptRuns(*storage, dropped)) out.grids.push_back(Held(std::move(part)));
        } else {
          out.grids.push_back(Held(std::move(storage)));
        }
      }
      AddTime(shadeNs_, t1);
    } catch (...) {
      Fail();
      out = ShadedPiece();
    }
  }
  piece.prim.reset();
  return out;
}

void Renderer::Attach(uint64_t id, const ShadedPiece& shaded, const BucketRange& range, int k) {
  for (int by = range.by0; by <= range.by1; ++by)
    for (int bx = range.bx0; bx <= range.bx1; ++bx) {
      const int b = by * bucketsX_ + bx;
      if (b <= k) continue;
      if (!shaded.grids.empty() && shaded.actual.Contains(bx, by)) {
        std::lock_guard<std::mutex> lock(slots_[b].mutex);
        for (const auto& grid : shaded.grids) slots_[b].grids.emplace_back(id, grid);
      }
      Release(b);
    }
}

std::shared_ptr<const hider::ShadedGridStorage> Renderer::Held(std::shared_ptr<const hider::ShadedGridStorage> grid) {
  // A points grid holds one disk per vertex.
  const int64_t n = grid->radius.empty() ? static_cast<int64_t>(grid->nu) * grid->nv
                                         : static_cast<int64_t>(grid->x.size());
  const int64_t now = held_ += n;
  int64_t peak = peakHeld_.load();
  while (now > peak && !peakHeld_.compare_exchange_weak(peak, now)) {
  }
  const hider::ShadedGridStorage* raw = grid.get();
  // Aliasing owner: the count drops when the last bucket lets the grid go.
  return std::shared_ptr<const hider::ShadedGridStorage>(
      raw, [this, n, owner = std::move(grid)](const hider::ShadedGridStorage*) mutable {
        held_ -= n;
        owner.reset();
      });
}

int Renderer::NextInRange(const BucketRange& r, int k) const {
  if (r.Empty()) return -1;
  const int bx = k % bucketsX_, by = k / bucketsX_;
  if (by < r.by0) return r.by0 * bucketsX_ + r.bx0;
  if (by > r.by1) return -1;
  if (bx < r.bx0) return by * bucketsX_ + r.bx0;
  if (bx < r.bx1) return k + 1;
  return by < r.by1 ? (by + 1) * bucketsX_ + r.bx0 : -1;
}

void Renderer::Defer(ReadyPiece& ready, int k) {
  const int next = NextInRange(ready.range, k);
  if (next < 0) {
    ++occluded_;
    ready.piece.prim.reset();
    return;
  }
  // Bucket `next` counts this piece in its pending count: it cannot have
  // been hidden yet, and is released once the piece is in its list.
  {
    std::lock_guard<std::mutex> lock(slots_[next].mutex);
    slots_[next].ready.push_back(std::move(ready));
  }
  Release(next);
}

void Renderer::Release(int k) {
  if (--slots_[k].pending == 0) tasks_.run([this, k] { Hide(k); });
}

void Renderer::Fail() {
  std::lock_guard<std::mutex> lock(failureMutex_);
  if (!failure_) failure_ = std::current_exception();
  failed_ = true;
}

void Renderer::Hide(int k) {
  Clock::time_point t0 = Clock::now();
  int64_t shadingNs = 0;  // spent dicing and shading here: counted as dice and shade time
  BucketSlot& slot = slots_[k];
  const int bx = k % bucketsX_, by = k / bucketsX_;
  std::vector<std::pair<uint64_t, std::shared_ptr<const hider::ShadedGridStorage>>> grids;
  std::vector<ReadyPiece> ready;
  {
    std::lock_guard<std::mutex> lock(slot.mutex);
    grids.swap(slot.grids);
    ready.swap(slot.ready);
  }
  hider::Bucket* bucket = nullptr;
  if (!failed_.load()) {
    try {
      // First the grids shaded by earlier buckets, in job order.
      std::stable_sort(grids.begin(), grids.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      std::unique_ptr<hider::Bucket>& local = buckets_.local();
      if (!local) local = std::make_unique<hider::Bucket>(frame_);
      bucket = local.get();
      bucket->Reset(bx, by);
      for (const auto& g : grids) bucket->Insert(g.second->View());
    } catch (...) {
      Fail();
      bucket = nullptr;
    }
  }
  grids.clear();
  // Then the pieces waiting here, nearest first (job order on equal depth,
  // whatever order they arrived in): each is diced and shaded unless what
  // the bucket already holds hides it.
  std::sort(ready.begin(), ready.end(), [](const ReadyPiece& a, const ReadyPiece& b) {
    return a.zmin < b.zmin || (a.zmin == b.zmin && a.id < b.id);
  });
  // Up to RenderSettings::shadeBatch pieces at a time, diced and shaded in
  // parallel, then inserted and handed on in order. A piece joins a batch
  // when the pieces before it in the batch cannot change its occlusion test
  // (their raster bounds miss its own, or it is never culled): the same
  // pieces are culled as one at a time. A displaced piece joins whatever it
  // overlaps: its bound, widened by the displacement bound, is seldom
  // culled, and its shading is the expensive part (the displaced landscape
  // renders 1.3x faster on 2 threads). Batches depend on the pieces alone,
  // never on the threads: the same pieces are culled, the same image made
  // with any number of threads.
  const bool culling = bucket && settings_.occlusionCulling;
  auto occluded = [&](const ReadyPiece& r) {
    return bucket && culling && r.occludable && !failed_.load() &&
           bucket->Occluded(r.x0, r.y0, r.x1, r.y1, r.zmin);
  };
  auto independent = [&](const ReadyPiece& r, ReadyPiece* const* before, size_t n) {
    if (!culling || !r.occludable || r.piece.info->displacementRadius > 0.0) return true;
    for (size_t i = 0; i < n; ++i) {
      const ReadyPiece& b = *before[i];
      if (!b.occludable) return false;  // no raster bound: may reach anywhere
      if (b.x0 <= r.x1 && r.x0 <= b.x1 && b.y0 <= r.y1 && r.y0 <= b.y1) return false;
    }
    return true;
  };
  const size_t batchSize = size_t(std::clamp(settings_.shadeBatch, 1, kMaxShadeBatch));
  ReadyPiece* batch[kMaxShadeBatch];
  ShadedPiece shaded[kMaxShadeBatch];
  for (size_t at = 0; at < ready.size();) {
    size_t n = 0;
    while (at < ready.size() && n < batchSize) {
      ReadyPiece& r = ready[at];
      if (n > 0 && !independent(r, batch, n)) break;
      ++at;
      if (occluded(r)) {
        Defer(r, k);
        continue;
      }
      batch[n++] = &r;
    }
    Clock::time_point ts = Clock::now();
    auto diceShade = [&](size_t i) {
      shaded[i] = bucket ? DiceShade(*batch[i]) : ShadedPiece();
      batch[i]->piece.prim.reset();
    };
    if (n > 1 && bucket && threads_ > 1) {
      // Isolated: while it waits this thread runs only the batch's pieces,
      // never another bucket's hide step (which would reuse its bucket).
      tbb::this_task_arena::isolate([&] {
        tbb::task_group group;
        for (size_t i = 1; i < n; ++i) group.run([&diceShade, i] { diceShade(i); });
        diceShade(0);
        group.wait();
      });
    } else {
      for (size_t i = 0; i < n; ++i) diceShade(i);
    }
    shadingNs += std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - ts).count();
    for (size_t i = 0; i < n; ++i) {
      ReadyPiece& r = *batch[i];
      if (bucket && !shaded[i].grids.empty() && r.range.Contains(bx, by) && shaded[i].actual.Contains(bx, by)) {
        try {
          for (const auto& grid : shaded[i].grids) bucket->Insert(grid->View());
        } catch (...) {
          Fail();
          bucket = nullptr;
        }
      }
      Attach(r.id, shaded[i], r.range, k);
      shaded[i] = ShadedPiece();
    }
  }
  ready.clear();
  if (bucket && !failed_.load()) {
    try {
      hider::PixelBlock block;
      bucket->Resolve(block);
      hider_.GetFrame().Expose(block);
      if (settings_.onBlock) {
        std::lock_guard<std::mutex> lock(blockMutex_);
        settings_.onBlock(block);
      }
      hider_.Write(std::move(block));
      ++delivered_;
    } catch (...) {
      Fail();
    }
  }
  hideNs_ -= shadingNs;
  AddTime(hideNs_, t0);
  std::lock_guard<std::mutex> lock(schedule_);
  slot.hidden = true;
  const int total = bucketsX_ * bucketsY_;
  while (lowestUnhidden_ < total && slots_[lowestUnhidden_].hidden) ++lowestUnhidden_;
  if (settings_.progress) {
    int done = static_cast<int>(delivered_.load());
    int percent = total > 0 ? done * 100 / total : 100;
    // A terminal's line is redrawn at each percent; a file or a pipe gets a
    // line at each tenth (a log would hold hundreds of carriage returns).
    const bool terminal = isatty(STDERR_FILENO);
    const int step = terminal ? percent : percent / 10 * 10;
    if (step != lastProgress_ && (terminal || step > 0)) {
      lastProgress_ = step;
      if (terminal) {
        std::fprintf(stderr, "\rreyes: %d/%d buckets (%d%%)", done, total, percent);
        if (done == total) std::fprintf(stderr, "\n");
      } else {
        std::fprintf(stderr, "reyes: %d%% (%d/%d buckets)\n", step, done, total);
      }
      std::fflush(stderr);
    }
  }
  StartGeometryLocked();
}

void Renderer::StartGeometryLocked() {
  const int total = bucketsX_ * bucketsY_;
  if (geometryRunning_ || nextGeometry_ >= total || failed_.load()) return;
  if (settings_.cancel && settings_.cancel->load()) {
    cancelled_ = true;
    return;
  }
  if (nextGeometry_ >= lowestUnhidden_ + window_) return;
  geometryRunning_ = true;
  const int k = nextGeometry_;
  tasks_.run([this, k] { Geometry(k); });
}

void Renderer::Geometry(int k) {
  Clock::time_point t0 = Clock::now();
  std::vector<Piece> stack;
  std::vector<Piece> queue;
  queue.swap(slots_[k].queue);
  for (size_t i = queue.size(); i-- > 0;) stack.push_back(std::move(queue[i]));
  queue.clear();
  try {
    while (!stack.empty() && !failed_.load()) {
      // Roots that are planned, next on the stack one after another (every
      // primitive of the scene at bucket 0, a mesh's faces): planned in
      // parallel, each on its own, then their leaves taken in the order one
      // plan at a time would take them (the first root's on top). The same
      // leaves, the same order, the same image.
      size_t run = 0;
      while (run < stack.size() && run < kParallelPlans && WouldPlan(stack[stack.size() - 1 - run])) ++run;
      if (run >= 2) {
        std::vector<Piece> roots(run);
        for (size_t i = 0; i < run; ++i) roots[i] = std::move(stack[stack.size() - 1 - i]);
        stack.resize(stack.size() - run);
        std::vector<std::vector<Piece>> leaves(run);
        tbb::parallel_for(size_t(0), run, [&](size_t i) { dicer_->PlanRoot(std::move(roots[i]), leaves[i]); });
        for (size_t i = run; i-- > 0;)
          for (Piece& leaf : leaves[i]) stack.push_back(std::move(leaf));
        continue;
      }
      Piece piece = std::move(stack.back());
      stack.pop_back();
      Process(std::move(piece), k, stack);
    }
  } catch (...) {
    Fail();
  }
  AddTime(boundNs_, t0);
  Release(k);
  std::lock_guard<std::mutex> lock(schedule_);
  geometryRunning_ = false;
  nextGeometry_ = k + 1;
  StartGeometryLocked();
}

bool Renderer::Run(RenderStats* stats) {
  Clock::time_point start = Clock::now();
  Prepare();
  {
    std::lock_guard<std::mutex> lock(schedule_);
    StartGeometryLocked();
  }
  tasks_.wait();
  const int total = bucketsX_ * bucketsY_;
  bool ok = true;
  if (failure_) {
    ok = false;
    hider_.Abort();
    try {
      std::rethrow_exception(failure_);
    } catch (const std::exception& e) {
      sink_.Error(scene_.worldBegin, std::string("render failed: ") + e.what());
    } catch (...) {
      sink_.Error(scene_.worldBegin, "render failed");
    }
  } else {
    try {
      hider_.Close();
    } catch (const std::exception& e) {
      sink_.Error(scene_.worldBegin, std::string("cannot write the image: ") + e.what());
      ok = false;
    }
    if (static_cast<int>(delivered_.load()) < total) {
      cancelled_ = true;
      if (settings_.progress && isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
      sink_.Warning(scene_.worldBegin, "render interrupted: " + std::to_string(delivered_.load()) +
                                           " of " + std::to_string(total) +
                                           " buckets finished; the rest of the image is empty");
    }
  }
  // Reported once per render, at the first primitive (in job order) concerned.
  if (violations_ > 0)
    sink_.Warning(firstViolation_.Loc(),
                  std::to_string(violations_.load()) +
                      " grids were displaced beyond their displacement bound (Attribute \"displacementbound\"; the first "
                      "from this "
                      "primitive); parts of them may be missing from buckets they were not bound to");
  if (nonFinitePoints_ > 0)
    sink_.Warning(firstNonFinite_.Loc(),
                  std::to_string(nonFinitePoints_.load()) +
                      " shaded points had a NaN or infinite colour, opacity or position (the first on this "
                      "primitive); the " +
                      std::to_string(nonFiniteMicropolygons_.load()) +
                      " micropolygons touching them were left out of the image");
  if (counts_.keysOutOfStep > 0)
    sink_.Warning(scene_.worldBegin, std::to_string(counts_.keysOutOfStep.load()) +
                                         " pieces of deforming primitives split or diced otherwise at a later "
                                         "motion key; they render without deformation blur");
  if (settings_.profile) {
    // Merged by shader name and code (not by thread), so the counts do not
    // depend on which thread shaded which grid.
    for (const slvm::vm::Profile& p : profiles_) settings_.profile->Merge(p);
  }
  if (stats) {
    stats->primitives = primitives_;
    stats->splits = counts_.splits;
    stats->eyeSplits = counts_.eyeSplits;
    stats->eyeClipped = eyeClipped_;
    stats->remeasured = counts_.remeasured;
    stats->overBudget = counts_.overBudget;
    stats->areaMicropolygons = measuredMicropolygons_;
    stats->calledForMicropolygons = double(calledFor1024_.load()) / 1024.0;
    stats->culled = counts_.culled;
    stats->grids = gridCount_;
    stats->micropolygons = micropolygons_;
    stats->shadedPoints = shadedPoints_;
    stats->peakHeldMicropolygons = static_cast<uint64_t>(peakHeld_.load());
    stats->occluded = occluded_;
    stats->displacementViolations = violations_;
    stats->nonFinitePoints = nonFinitePoints_;
    stats->nonFiniteMicropolygons = nonFiniteMicropolygons_;
    stats->buckets = delivered_;
    stats->bucketsTotal = static_cast<uint64_t>(total);
    stats->boundSeconds = boundNs_.load() * 1e-9;
    stats->diceSeconds = diceNs_.load() * 1e-9;
    stats->shadeSeconds = shadeNs_.load() * 1e-9;
    stats->hideSeconds = hideNs_.load() * 1e-9;
    stats->wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    struct rusage usage {};
    if (getrusage(RUSAGE_SELF, &usage) == 0) stats->peakRssKb = usage.ru_maxrss;
    stats->cancelled = cancelled_;
  }
  return ok;
}

}  // namespace

std::string DisplayFileName(const std::string& name, const std::string& suffix) {
  if (suffix.empty()) return name;
  // The extension is what follows the last '.' of the last path component
  // (a leading '.' names a hidden file, not an extension).
  const size_t slash = name.find_last_of('/');
  const size_t base = slash == std::string::npos ? 0 : slash + 1;
  const size_t dot = name.find_last_of('.');
  if (dot == std::string::npos || dot <= base) return name + "." + suffix;
  return name.substr(0, dot) + "." + suffix + name.substr(dot);
}

bool RenderScene(const Scene& scene, const RenderSettings& settings, rib::DiagnosticSink& sink,
                 RenderStats* stats) {
  const Options& o = scene.options;
  hider::FrameOptions frameOptions = ToFrameOptions(o);
  if (settings.overrideCrop) {
    frameOptions.cropXMin = settings.cropWindow[0];
    frameOptions.cropXMax = settings.cropWindow[1];
    frameOptions.cropYMin = settings.cropWindow[2];
    frameOptions.cropYMax = settings.cropWindow[3];
  }
  SetLens(o, scene.spaces, &frameOptions);
  auto library = std::make_unique<ShaderLibrary>(o, sink);
  std::vector<Display> displays;
  std::vector<std::string> modes;  // per display: the mode for the hider, "" = refused
  if (settings.writeDisplays) {
    displays = o.displays;
    if (displays.empty()) {
      Display d;
      d.name = settings.defaultDisplay;
      d.type = "openexr";
      d.mode = "rgba";
      d.loc = scene.worldBegin;
      displays.push_back(d);
    }
    // The AOVs of every display, typed (aov.h) before the frame is laid out.
    std::vector<const ShaderBinding*> bound;  // one binding per shader name, found on first need
    auto outputType = [&](const std::string& name) -> std::string {
      if (bound.empty()) {
        std::set<std::string> names;
        for (const Primitive& rec : scene.primitives) {
          const Attributes& a = *rec.attributes;
          for (const ShaderBinding* b : {a.surface.get(), a.atmosphere.get(), a.displacement.get()})
            if (b && names.insert(b->name).second) bound.push_back(b);
        }
      }
      for (const ShaderBinding* b : bound) {
        std::shared_ptr<const slvm::vm::Shader> s = library->Find(b->name, b->loc);
        if (!s) continue;
        const slvm::Program& prog = s->program();
        const int idx = prog.FindParameter(name);
        if (idx < 0) continue;
        const slvm::Register& reg = prog.registers[static_cast<size_t>(prog.parameters[static_cast<size_t>(idx)].reg)];
        if (reg.output) return AovTypeName(static_cast<int>(reg.type.base), reg.type.arrayLen);
      }
      return "";
    };
    for (const Display& d : displays) {
      std::vector<hider::AovChannel> aovs = frameOptions.aovs;
      try {
        modes.push_back(ResolveDisplayMode(d, o, outputType, &aovs));
        frameOptions.aovs = std::move(aovs);
      } catch (const std::exception& e) {
        modes.emplace_back();
        sink.Error(d.loc.file ? d.loc : scene.worldBegin,
                   "Display \"" + d.name + "\": " + e.what() + "; this display is skipped");
      }
    }
  }
  std::unique_ptr<hider::Frame> frame;
  try {
    frame = std::make_unique<hider::Frame>(frameOptions);
  } catch (const std::exception& e) {
    sink.Error(scene.worldBegin, std::string("cannot render: ") + e.what());
    return false;
  }
  std::vector<hider::DisplaySpec> specs;
  std::vector<size_t> specFrom;  // per spec: its display
  if (settings.writeDisplays) {
    for (size_t i = 0; i < displays.size(); ++i) {
      const Display& d = displays[i];
      if (modes[i].empty()) continue;
      hider::DisplaySpec spec = ToDisplaySpec(d, o);
      spec.name = DisplayFileName(d.name, settings.displaySuffix);
      spec.mode = modes[i];
      SetDepthMapMatrices(scene.spaces, &spec);
      try {
        hider::CreateDisplay(spec);
        hider::SelectChannels(*frame, spec.mode);
        specs.push_back(spec);
        specFrom.push_back(i);
      } catch (const std::exception& e) {
        sink.Error(d.loc.file ? d.loc : scene.worldBegin,
                   "Display \"" + d.name + "\": " + e.what() + "; this display is skipped");
      }
    }
    if (specs.empty()) return false;
  }
  try {
    hider::Hider hider(frameOptions, specs);
    hider.Open();
    Renderer renderer(scene, settings, sink, hider, std::move(library));
    if (!renderer.Run(stats)) return false;
    if (stats)
      for (size_t k = 0; k < specs.size(); ++k) stats->displayFiles.emplace_back(displays[specFrom[k]].name, specs[k].name);
    return true;
  } catch (const std::exception& e) {
    sink.Error(scene.worldBegin, std::string("cannot render: ") + e.what());
    return false;
  }
}

std::string FormatRenderStats(const RenderStats& s) {
  char buffer[2048];
  std::snprintf(buffer, sizeof buffer,
                "  primitives               %llu\n"
                "  splits                   %llu (eye splits %llu)\n"
                "  culled                   %llu\n"
                "  occlusion culled         %llu (pieces hidden behind opaque depth, never diced)\n"
                "  diced across eye plane   %llu (only what lies in front of the eye kept)\n"
                "  measured again           %llu (pieces far coarser on screen than the shading rate)\n"
                "  over budget              %llu (roots diced coarser to stay within %g screens of micropolygons)\n"
                "  grids                    %llu\n"
                "  micropolygons            %llu (at most %llu held at once, in buckets in flight)\n"
                "  dicing ratio             %.3f (micropolygons per raster area / ShadingRate, grids in front)\n"
                "  shaded points            %llu\n"
                "  displacement violations  %llu\n"
                "  non-finite shaded points %llu (micropolygons left out %llu)\n"
                "  buckets                  %llu of %llu%s\n"
                "  time bound/split         %.3f s (serial)\n"
                "  time dice                %.3f s (summed over threads)\n"
                "  time shade               %.3f s (summed over threads)\n"
                "  time hide                %.3f s (summed over threads)\n"
                "  time total               %.3f s\n"
                "  peak memory              %.1f MB\n",
                static_cast<unsigned long long>(s.primitives), static_cast<unsigned long long>(s.splits),
                static_cast<unsigned long long>(s.eyeSplits), static_cast<unsigned long long>(s.culled),
                static_cast<unsigned long long>(s.occluded),
                static_cast<unsigned long long>(s.eyeClipped), static_cast<unsigned long long>(s.remeasured),
                static_cast<unsigned long long>(s.overBudget), kBudgetScreens,
                static_cast<unsigned long long>(s.grids),
                static_cast<unsigned long long>(s.micropolygons),
                static_cast<unsigned long long>(s.peakHeldMicropolygons), s.DicingRatio(),
                static_cast<unsigned long long>(s.shadedPoints),
                static_cast<unsigned long long>(s.displacementViolations),
                static_cast<unsigned long long>(s.nonFinitePoints),
                static_cast<unsigned long long>(s.nonFiniteMicropolygons),
                static_cast<unsigned long long>(s.buckets),
                static_cast<unsigned long long>(s.bucketsTotal), s.cancelled ? " (interrupted)" : "",
                s.boundSeconds, s.diceSeconds, s.shadeSeconds, s.hideSeconds, s.wallSeconds,
                s.peakRssKb / 1024.0);
  return buffer;
}

}  // namespace reyes

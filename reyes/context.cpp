#include "reyes/context.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>
#include <vector>

#include "hider/display_types.h"
#include "primitives/trim.h"
#include "reyes/conditional.h"
#include "reyes/camera.h"
#include "reyes/known_options.h"
#include "reyes/make_texture.h"
#include "reyes/shader_params.h"
#include "rib/counts.h"
#include "rib/searchpath.h"

namespace reyes {
namespace {

using rib::Request;
using rib::RequestId;
using RequestPtr = std::shared_ptr<const Request>;
using RequestList = std::vector<RequestPtr>;
using RecordedBodies = std::map<std::string, std::shared_ptr<const RequestList>, std::less<>>;

/// The kinds of nested blocks, each closed by its own End request.
enum class BlockKind { Frame, World, Attribute, Transform, Solid };

const char* BeginName(BlockKind kind) {
  switch (kind) {
    case BlockKind::Frame: return "FrameBegin";
    case BlockKind::World: return "WorldBegin";
    case BlockKind::Attribute: return "AttributeBegin";
    case BlockKind::Transform: return "TransformBegin";
    case BlockKind::Solid: return "SolidBegin";
  }
  return "?";
}

std::string Where(const rib::Location& loc) {
  return loc.FileName() + ":" + std::to_string(loc.line);
}

std::string Name(RequestId id) { return std::string(rib::RequestName(id)); }

// The requests that make geometry: those with primitive variables (one list,
// in rib/counts) plus the two whose geometry comes from elsewhere.
bool IsGeometry(RequestId id) {
  return rib::IsGeometric(id) || id == RequestId::Procedural || id == RequestId::Geometry;
}

bool IsTransform(RequestId id) {
  switch (id) {
    case RequestId::Identity:
    case RequestId::Transform:
    case RequestId::ConcatTransform:
    case RequestId::Perspective:
    case RequestId::Translate:
    case RequestId::Rotate:
    case RequestId::Scale:
    case RequestId::Skew: return true;
    default: return false;
  }
}

/// Requests that may carry motion keys besides transforms and geometry.
bool IsMotionAttribute(RequestId id) {
  switch (id) {
    case RequestId::Color:
    case RequestId::Opacity:
    case RequestId::TextureCoordinates:
    case RequestId::Surface:
    case RequestId::Displacement:
    case RequestId::Atmosphere:
    case RequestId::Interior:
    case RequestId::Exterior:
    case RequestId::Deformation:
    case RequestId::LightSource:
    case RequestId::AreaLightSource:
    case RequestId::ShadingRate:
    case RequestId::Bound:
    case RequestId::Detail: return true;
    default: return false;
  }
}

/// Options: valid only outside the world block.
bool IsOption(RequestId id) {
  switch (id) {
    case RequestId::Format:
    case RequestId::FrameAspectRatio:
    case RequestId::ScreenWindow:
    case RequestId::CropWindow:
    case RequestId::Projection:
    case RequestId::Clipping:
    case RequestId::ClippingPlane:
    case RequestId::DepthOfField:
    case RequestId::Shutter:
    case RequestId::PixelVariance:
    case RequestId::PixelSamples:
    case RequestId::PixelFilter:
    case RequestId::Exposure:
    case RequestId::Imager:
    case RequestId::Quantize:
    case RequestId::Display:
    case RequestId::DisplayChannel:
    case RequestId::Hider:
    case RequestId::ColorSamples:
    case RequestId::RelativeDetail:
    case RequestId::Option:
    case RequestId::Camera: return true;
    default: return false;
  }
}

/// Positional arguments a signature requires (letters before '|', without P).
size_t RequiredArgs(std::string_view signature) {
  size_t n = 0;
  for (char c : signature) {
    if (c == '|') break;
    if (c == 'P' || (c >= '0' && c <= '9')) continue;
    ++n;
  }
  return n;
}

/// A number as a message shows it: 1e+38, 0.25, nan.
std::string FormatNumber(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", static_cast<double>(v));
  return text;
}

float ArgFloat(const Request& r, size_t i) {
  if (i >= r.args.size()) return 0.0f;
  const rib::Arg& a = r.args[i];
  if (!a.floats.empty()) return a.floats[0];
  if (!a.ints.empty()) return static_cast<float>(a.ints[0]);
  return 0.0f;
}

int ArgInt(const Request& r, size_t i) {
  if (i >= r.args.size()) return 0;
  const rib::Arg& a = r.args[i];
  if (!a.ints.empty()) return a.ints[0];
  if (!a.floats.empty()) return ClampToInt(a.floats[0]);
  return 0;
}

std::string ArgString(const Request& r, size_t i) {
  if (i >= r.args.size() || r.args[i].strings.empty()) return std::string();
  return r.args[i].strings[0];
}

std::vector<float> ArgFloats(const Request& r, size_t i) {
  if (i >= r.args.size()) return {};
  const rib::Arg& a = r.args[i];
  if (!a.floats.empty()) return a.floats;
  return std::vector<float>(a.ints.begin(), a.ints.end());
}

std::vector<int> ArgInts(const Request& r, size_t i) {
  if (i >= r.args.size()) return {};
  const rib::Arg& a = r.args[i];
  if (!a.ints.empty()) return a.ints;
  std::vector<int> out;
  for (float f : a.floats) out.push_back(ClampToInt(f));
  return out;
}

/// A handle argument (integer or string) as one string key.
std::string HandleKey(const Request& r, size_t i) {
  if (i >= r.args.size()) return std::string();
  const rib::Arg& a = r.args[i];
  if (!a.strings.empty()) return a.strings[0];
  if (!a.ints.empty()) return std::to_string(a.ints[0]);
  if (!a.floats.empty()) return std::to_string(ClampToInt(a.floats[0]));
  return std::string();
}

bool IsStandardSpace(std::string_view name) {
  return name == "object" || name == "shader" || name == "world" || name == "camera" ||
         name == "current" || name == "screen" || name == "raster" || name == "NDC";
}

}  // namespace

class Context::Impl {
 public:
  Impl(rib::DiagnosticSink& sink, SceneCallback onWorldEnd, ContextOptions contextOptions)
      : sink_(sink),
        onWorldEnd_(std::move(onWorldEnd)),
        contextOptions_(std::move(contextOptions)),
        attributes_(std::make_shared<Attributes>()) {
    // Until RIB sets a search path, it is the default ("&" then means it too).
    for (const auto& [kind, path] : contextOptions_.defaultSearchPaths) {
      rib::Parameter p;
      p.name = kind;
      p.decl.type = rib::DataType::String;
      p.strings = {path};
      options_.user.Set("searchpath", p);
    }
  }

  void Handle(const Request& r, const RequestPtr* shared);

  const Options& CurrentOptions() const { return options_; }
  const Attributes& CurrentAttributes() const { return *attributes_; }
  const MovingTransform& CurrentTransform() const { return transform_; }
  bool InWorld() const { return scene_ != nullptr; }
  int BlockDepth() const { return static_cast<int>(blocks_.size()); }
  std::optional<Matrix4> CameraFromSpace(std::string_view space) const;

 private:
  /// One open block and what its End restores.
  struct Block {
    BlockKind kind;
    bool isInstance = false;  ///< pushed by ObjectInstance, closed only by it
    rib::Location loc;
    std::shared_ptr<Attributes> attributes;
    MovingTransform transform;
    std::optional<Options> options;   ///< Frame only
    NamedSpaces named;              ///< Frame and World
    RecordedBodies objects, archives; ///< Frame and World
  };
  /// An ObjectBegin or ArchiveBegin being recorded.
  struct Recording {
    bool isObject = true;
    std::string key;
    rib::Location loc;
    RequestList requests;
    int nestedArchives = 0;
  };
  /// Why two keys of a deforming primitive cannot be interpolated (another
  /// number of arguments or values, other integers or strings), or "".
  static std::string TopologyDifference(const Request& a, const Request& b);
  /// A moving transform where it stands when the shutter opens (the
  /// primitives are diced and shaded there; so are shader, light and named
  /// spaces): the first key when it does not move.
  Matrix4 AtOpen(const MovingTransform& t) const { return t.At(options_.ShutterOpen()); }
  /// A MotionBegin block being collected.
  struct Motion {
    std::vector<float> times;
    rib::Location loc;
    RequestList requests;
  };

  void Error(const Request& r, const std::string& message) { sink_.Error(r.loc, message); }
  void Warning(const Request& r, const std::string& message) { sink_.Warning(r.loc, message); }
  /// v bounded to [lo, hi] (NaN: lo), with a warning naming `what` when it was outside.
  float Bounded(const Request& r, const std::string& what, float v, float lo, float hi) {
    if (v >= lo && v <= hi) return v;
    const float bounded = v > hi ? hi : lo;
    Warning(r, what + " " + FormatNumber(v) + " is out of range; using " + FormatNumber(bounded));
    return bounded;
  }
  void WarnOnce(const Request& r, const std::string& message) {
    if (warnedOnce_.insert(r.id).second) Warning(r, message);
  }
  /// Warns with `message` once per render (until the next WorldEnd).
  void WarnOncePerRender(const Request& r, const std::string& message) {
    if (warnedThisRender_.insert(message).second) Warning(r, message);
  }
  /// Counts a request of kind `id` for the next render's list of what it
  /// parses but does not render (nothing when IsRendered(id)).
  void CountIfNotRendered(RequestId id, const rib::Location& loc,
                          const std::string& rendered = "") {
    if (!IsRendered(id)) CountNotRendered(Name(id), loc, rendered);
  }
  /// Counts a request the next render parses but does not render, under `what`.
  void CountNotRendered(const std::string& what, const rib::Location& loc,
                        const std::string& rendered = "", bool laterRelease = false) {
    for (NotRendered& n : skipped_)
      if (n.what == what) {
        ++n.count;
        return;
      }
    skipped_.push_back({what, 1, loc, rendered, laterRelease});
  }
  /// Skips a request of a later RenderMan release, with one warning per
  /// request name per render, and counts it among those not rendered.
  void SkipLaterRelease(const Request& r) {
    const std::string consequence(rib::LaterReleaseConsequence(r.id));
    WarnOncePerRender(r, Name(r.id) + ": a request of a later RenderMan release; skipped, " +
                             consequence);
    CountNotRendered(Name(r.id), r.loc, consequence, true);
  }
  /// IfBegin, ElseIf, Else, IfEnd and the requests of a branch not taken:
  /// true when `r` is consumed here.
  bool Conditional(const Request& r);
  /// The truth of an IfBegin/ElseIf expression; false with a warning when
  /// it cannot be evaluated.
  bool Condition(const Request& r);
  /// Display: the file display standing in for a type no driver has.
  void FallBackToFileDisplay(const Request& r, Display* d);
  static RequestPtr Share(const Request& r, const RequestPtr* shared) {
    return shared ? *shared : std::make_shared<const Request>(r);
  }
  /// The attributes for writing; copied first if a snapshot shares them.
  Attributes& MutableAttributes() {
    if (attributes_.use_count() > 1) attributes_ = std::make_shared<Attributes>(*attributes_);
    return *attributes_;
  }
  bool InFrame() const {
    for (const Block& b : blocks_)
      if (b.kind == BlockKind::Frame) return true;
    return false;
  }

  void Dispatch(const Request& r, const RequestPtr* shared);
  bool Record(const Request& r, const RequestPtr* shared);
  void FinishRecording();
  void FinishMotion();

  void PushBlock(BlockKind kind, const Request& r);
  bool CloseBlocksAbove(BlockKind kind, const Request& r);
  void PopTop();
  void EndBlock(BlockKind kind, const Request& r);

  void WorldBegin(const Request& r);
  void WorldEnd(const Request& r);
  bool TransformKey(const Request& r, size_t key, const Matrix4& base, Matrix4* out);
  void ApplyTransform(const Request& r);
  void CoordSysTransform(const Request& r);
  void AddPrimitive(const RequestList& keys, const std::vector<float>& times, const Request& r);
  void ObjectInstance(const Request& r);
  void HandleOption(const Request& r);
  void HandleAttribute(const Request& r);
  rib::ParamList KnownParams(const Request& r);
  void LightSource(const Request& r, bool isArea);
  void SetShader(const Request& r, std::shared_ptr<const ShaderBinding> Attributes::*slot);
  /// The parameters of a shader request, the undeclared ones typed from the shader.
  rib::ParamList ShaderParams(const Request& r) {
    return TypeShaderParameters(r, signatures_, options_.SearchPath("shader"), sink_,
                                UntypedParameters::Drop);
  }
  void BasisRequest(const Request& r);
  void TrimCurve(const Request& r);
  SpaceTable CurrentSpaceTable() const;

  rib::DiagnosticSink& sink_;
  SceneCallback onWorldEnd_;
  ContextOptions contextOptions_;

  Options options_;
  std::map<std::string, std::string> declared_;  ///< Declare'd name -> type text
  std::shared_ptr<Attributes> attributes_;
  MovingTransform transform_;
  std::vector<Block> blocks_;
  MovingTransform cameraFromWorld_;
  NamedSpaces named_;
  RecordedBodies objects_, archives_;
  std::optional<Recording> recording_;
  std::optional<Motion> motion_;
  std::shared_ptr<Scene> scene_;
  std::map<std::string, int, std::less<>> lightHandles_;
  int replayDepth_ = 0;
  std::set<RequestId> warnedOnce_;
  std::set<std::string> warnedThisRender_;
  std::vector<NotRendered> skipped_;  ///< since the last WorldEnd
  ShaderSignatures signatures_;
  /// The open IfBegin blocks, outermost first.
  struct Branch {
    rib::Location loc;          ///< the IfBegin
    bool enclosingKept = true;  ///< the block around this one is kept
    bool taken = false;         ///< a branch of this block was kept
    bool kept = true;           ///< the requests now read are kept
    bool sawElse = false;
  };
  std::vector<Branch> branches_;

 public:
  /// Reports the IfBegin blocks the stream never closed.
  void Finish() {
    for (const Branch& b : branches_) sink_.Error(b.loc, "IfBegin has no IfEnd");
    branches_.clear();
  }
};

void Context::Impl::Handle(const Request& r, const RequestPtr* shared) {
  if (r.id >= RequestId::Count) {
    Error(r, "unknown request");
    return;
  }
  size_t required = RequiredArgs(rib::RequestSignature(r.id));
  if (r.args.size() < required) {
    Error(r, Name(r.id) + " expects " + std::to_string(required) + " arguments, got " +
                 std::to_string(r.args.size()));
    return;
  }
  if (Conditional(r)) return;
  if (recording_ && Record(r, shared)) return;
  if (motion_) {
    if (r.id == RequestId::MotionEnd) {
      FinishMotion();
      return;
    }
    if (IsTransform(r.id) || IsGeometry(r.id) || IsMotionAttribute(r.id)) {
      motion_->requests.push_back(Share(r, shared));
      return;
    }
    Error(r, "MotionBegin at " + Where(motion_->loc) + " is not closed by MotionEnd before " +
                 Name(r.id));
    FinishMotion();
  }
  Dispatch(r, shared);
}

bool Context::Impl::Conditional(const Request& r) {
  const bool kept = branches_.empty() || branches_.back().kept;
  switch (r.id) {
    case RequestId::IfBegin: {
      Branch b;
      b.loc = r.loc;
      b.enclosingKept = kept;
      b.taken = kept && Condition(r);
      b.kept = b.taken;
      branches_.push_back(b);
      return true;
    }
    case RequestId::ElseIf:
    case RequestId::Else: {
      if (branches_.empty()) {
        Error(r, Name(r.id) + " without IfBegin");
        return true;
      }
      Branch& b = branches_.back();
      if (b.sawElse) {
        Error(r, Name(r.id) + " after Else (the IfBegin at " + Where(b.loc) + ")");
        b.kept = false;
        return true;
      }
      if (r.id == RequestId::Else) b.sawElse = true;
      const bool candidate = b.enclosingKept && !b.taken;
      b.kept = candidate && (r.id == RequestId::Else || Condition(r));
      b.taken = b.taken || b.kept;
      return true;
    }
    case RequestId::IfEnd:
      if (branches_.empty())
        Error(r, "IfEnd without IfBegin");
      else
        branches_.pop_back();
      return true;
    default: return !kept;
  }
}

bool Context::Impl::Condition(const Request& r) {
  const std::string expression = ArgString(r, 0);
  const UserParams& user = options_.user;
  const int frame = options_.frameNumber;
  auto lookup = [&](std::string_view name) {
    ConditionValue v;
    if (name == "Frame") {
      v.defined = true;
      v.number = frame;
      return v;
    }
    // $Attribute:user:NAME, $Option:user:NAME, or $user:NAME / $NAME: the
    // attribute when the current attributes set it, else the option.
    bool attribute = true, option = true;
    if (name.substr(0, 10) == "Attribute:") {
      name.remove_prefix(10);
      option = false;
    } else if (name.substr(0, 7) == "Option:") {
      name.remove_prefix(7);
      attribute = false;
    }
    std::string_view key = name.substr(0, 5) == "user:" ? name.substr(5) : name;
    const rib::Parameter* p = attribute ? CurrentAttributes().user.Find("user", key) : nullptr;
    if (!p && option) p = user.Find("user", key);
    if (!p) return v;
    v.defined = true;
    if (p->decl.type == rib::DataType::String) {
      v.isString = true;
      v.text = p->strings.empty() ? std::string() : p->strings[0];
    } else if (p->decl.type == rib::DataType::Integer) {
      v.number = p->ints.empty() ? 0 : p->ints[0];
    } else {
      v.number = p->floats.empty() ? 0 : p->floats[0];
    }
    return v;
  };
  bool result = false;
  std::string error;
  if (EvaluateCondition(expression, lookup, &result, &error)) return result;
  WarnOncePerRender(r, Name(r.id) + " \"" + expression + "\": " + error +
                           "; taken as false (this renderer evaluates comparisons and =~ "
                           "matches of Attribute and Option \"user\" values, defined(), !, && and ||)");
  return false;
}

bool Context::Impl::Record(const Request& r, const RequestPtr* shared) {
  Recording& rec = *recording_;
  const char* what = rec.isObject ? "ObjectBegin" : "ArchiveBegin";
  switch (r.id) {
    case RequestId::ObjectEnd:
      if (rec.isObject) {
        FinishRecording();
        return true;
      }
      break;
    case RequestId::ArchiveEnd:
      if (!rec.isObject && rec.nestedArchives == 0) {
        FinishRecording();
        return true;
      }
      if (!rec.isObject) --rec.nestedArchives;
      break;
    case RequestId::ArchiveBegin:
      if (!rec.isObject) ++rec.nestedArchives;
      break;
    case RequestId::ObjectBegin:
      if (rec.isObject) {
        Error(r, "ObjectBegin inside the object definition begun at " + Where(rec.loc));
        return true;
      }
      break;
    case RequestId::FrameBegin:
    case RequestId::FrameEnd:
    case RequestId::WorldBegin:
    case RequestId::WorldEnd:
      Error(r, std::string(what) + " at " + Where(rec.loc) + " is not closed before " +
                   Name(r.id));
      FinishRecording();
      return false;
    default: break;
  }
  rec.requests.push_back(Share(r, shared));
  return true;
}

void Context::Impl::FinishRecording() {
  Recording rec = std::move(*recording_);
  recording_.reset();
  auto body = std::make_shared<const RequestList>(std::move(rec.requests));
  (rec.isObject ? objects_ : archives_)[rec.key] = body;
}

void Context::Impl::FinishMotion() {
  Motion motion = std::move(*motion_);
  motion_.reset();
  if (motion.requests.empty()) {
    sink_.Warning(motion.loc, "MotionBegin block holds no request");
    return;
  }
  const Request& first = *motion.requests.front();
  size_t count = motion.requests.size();
  if (count != motion.times.size()) {
    sink_.Error(motion.loc, "MotionBegin has " + std::to_string(motion.times.size()) +
                                " times but the block holds " + std::to_string(count) +
                                " requests");
    count = std::min(count, motion.times.size());
    if (count == 0) return;
    motion.requests.resize(count);
    motion.times.resize(count);
  }
  bool allTransforms = true, allGeometry = true, allSame = true;
  for (const RequestPtr& r : motion.requests) {
    allTransforms = allTransforms && IsTransform(r->id);
    allGeometry = allGeometry && IsGeometry(r->id);
    allSame = allSame && r->id == first.id;
  }
  if (count == 1) {
    Dispatch(first, &motion.requests.front());
    return;
  }
  if (allTransforms) {
    const MovingTransform& base = transform_;
    bool baseMatches = base.IsMoving() && base.keys.size() == count && base.times == motion.times;
    bool relative = true;
    for (const RequestPtr& r : motion.requests)
      relative = relative && r->id != RequestId::Identity && r->id != RequestId::Transform;
    if (base.IsMoving() && !baseMatches && relative) {
      // Moving already at other times (the camera, an outer block): both
      // taken at the union of the times, each interpolated between its own.
      std::vector<float> times = base.times;
      times.insert(times.end(), motion.times.begin(), motion.times.end());
      std::sort(times.begin(), times.end());
      times.erase(std::unique(times.begin(), times.end()), times.end());
      MovingTransform moved;
      moved.times = times;
      moved.keys.clear();
      for (float t : times) {
        const Matrix4 at = base.At(t);
        size_t k = 0;
        while (k + 2 < count && t >= motion.times[k + 1]) ++k;
        const double span = double(motion.times[k + 1]) - double(motion.times[k]);
        const double w = span > 0.0 ? std::clamp((double(t) - motion.times[k]) / span, 0.0, 1.0) : 0.0;
        Matrix4 a, b;
        if (!TransformKey(*motion.requests[k], k, at, &a) || !TransformKey(*motion.requests[k + 1], k + 1, at, &b))
          return;
        Matrix4 key;
        for (int r = 0; r < 4; ++r)
          for (int c = 0; c < 4; ++c) key(r, c) = (1.0 - w) * a(r, c) + w * b(r, c);
        moved.keys.push_back(key);
      }
      transform_ = std::move(moved);
      return;
    }
    if (base.IsMoving() && !baseMatches)
      sink_.Error(motion.loc, "MotionBegin times do not match the motion of the current "
                              "transform; using its first key");
    MovingTransform moved;
    moved.times = motion.times;
    moved.keys.clear();
    for (size_t k = 0; k < count; ++k) {
      Matrix4 key = baseMatches ? base.keys[k] : base.First();
      if (!TransformKey(*motion.requests[k], k, key, &key)) return;
      moved.keys.push_back(key);
    }
    transform_ = std::move(moved);
    return;
  }
  if (allGeometry && allSame) {
    // Deformation blur interpolates vertex by vertex: every key must have
    // the first's topology (its integers and strings, and as many values
    // in each argument and parameter).
    for (size_t k = 1; k < count; ++k) {
      std::string why = TopologyDifference(first, *motion.requests[k]);
      if (why.empty()) continue;
      sink_.Error(motion.requests[k]->loc, "MotionBegin key " + std::to_string(k) + " of " + Name(first.id) +
                                               " differs from the first: " + why + "; only the first is used");
      AddPrimitive({motion.requests.front()}, {}, first);
      return;
    }
    AddPrimitive(motion.requests, motion.times, first);
    return;
  }
  if (!allSame) {
    sink_.Error(motion.loc, "MotionBegin block mixes " + Name(first.id) + " with other "
                            "requests; only the first is used");
  }
  Dispatch(first, &motion.requests.front());
}

std::string Context::Impl::TopologyDifference(const Request& a, const Request& b) {
  if (a.args.size() != b.args.size()) return "another number of arguments";
  for (size_t i = 0; i < a.args.size(); ++i) {
    const rib::Arg &x = a.args[i], &y = b.args[i];
    if (x.ints != y.ints || x.strings != y.strings || x.floats.size() != y.floats.size())
      return "argument " + std::to_string(i + 1) + " differs";
  }
  if (a.params.size() != b.params.size()) return "another parameter list";
  for (size_t i = 0; i < a.params.size(); ++i) {
    const rib::Parameter &x = a.params[i], &y = b.params[i];
    if (x.name != y.name || x.ValueCount() != y.ValueCount() || x.ints != y.ints || x.strings != y.strings)
      return "parameter \"" + x.name + "\" differs";
  }
  return "";
}

void Context::Impl::PushBlock(BlockKind kind, const Request& r) {
  Block b;
  b.kind = kind;
  b.loc = r.loc;
  b.attributes = attributes_;
  b.transform = transform_;
  if (kind == BlockKind::Frame) b.options = options_;
  if (kind == BlockKind::Frame || kind == BlockKind::World) {
    b.named = named_;
    b.objects = objects_;
    b.archives = archives_;
  }
  blocks_.push_back(std::move(b));
}

bool Context::Impl::CloseBlocksAbove(BlockKind kind, const Request& r) {
  // Search down to the nearest boundary: an End never closes a World or
  // Frame block, nor an object instance, it was not meant for.
  bool found = false;
  for (auto it = blocks_.rbegin(); it != blocks_.rend(); ++it) {
    if (it->kind == kind && !it->isInstance) {
      found = true;
      break;
    }
    if (it->isInstance || it->kind == BlockKind::World || it->kind == BlockKind::Frame) break;
  }
  if (!found) {
    Error(r, Name(r.id) + " without a matching " + BeginName(kind));
    return false;
  }
  while (blocks_.back().kind != kind) {
    Error(r, std::string(BeginName(blocks_.back().kind)) + " at " + Where(blocks_.back().loc) +
                 " is not closed before " + Name(r.id));
    PopTop();
  }
  return true;
}

void Context::Impl::PopTop() {
  Block b = std::move(blocks_.back());
  blocks_.pop_back();
  switch (b.kind) {
    case BlockKind::Frame:
      options_ = std::move(*b.options);
      [[fallthrough]];
    case BlockKind::World:
      named_ = std::move(b.named);
      objects_ = std::move(b.objects);
      archives_ = std::move(b.archives);
      [[fallthrough]];
    case BlockKind::Attribute:
    case BlockKind::Solid:  // RI 3.2: every begin-end pair but Transform and Motion saves attributes
      attributes_ = std::move(b.attributes);
      transform_ = std::move(b.transform);
      break;
    case BlockKind::Transform: transform_ = std::move(b.transform); break;
  }
}

void Context::Impl::EndBlock(BlockKind kind, const Request& r) {
  if (CloseBlocksAbove(kind, r)) PopTop();
}

SpaceTable Context::Impl::CurrentSpaceTable() const {
  if (scene_) {
    SpaceTable table = scene_->spaces;
    table.cameraFromNamed = named_;
    return table;
  }
  SpaceTable table = BuildSpaceTable(options_, Matrix4(), named_);
  return table;
}

std::optional<Matrix4> Context::Impl::CameraFromSpace(std::string_view space) const {
  if (space == "world" && !scene_) return std::nullopt;
  LocalSpaces local;
  local.cameraFromObject = AtOpen(transform_);
  local.cameraFromShader = AtOpen(transform_);
  local.scoped = attributes_->scopedSpaces.get();
  if (space == "current") return AtOpen(transform_);
  return CurrentSpaceTable().CameraFrom(space, local);
}

void Context::Impl::WorldBegin(const Request& r) {
  if (scene_) {
    Error(r, "WorldBegin inside the world block begun at " + Where(scene_->worldBegin));
    return;
  }
  cameraFromWorld_ = transform_;
  PushBlock(BlockKind::World, r);
  scene_ = std::make_shared<Scene>();
  scene_->options = options_;
  scene_->cameraFromWorld = cameraFromWorld_;
  scene_->spaces = BuildSpaceTable(options_, AtOpen(cameraFromWorld_), named_);
  scene_->worldBegin = r.loc;
  lightHandles_.clear();
  if (!attributes_->lights.empty() || attributes_->areaLight >= 0) {
    Attributes& a = MutableAttributes();
    a.lights.clear();
    a.areaLight = -1;
  }
}

void Context::Impl::WorldEnd(const Request& r) {
  if (!scene_) {
    Error(r, "WorldEnd without a matching WorldBegin");
    return;
  }
  if (!CloseBlocksAbove(BlockKind::World, r)) return;
  scene_->spaces.cameraFromNamed = named_;
  PopTop();
  const Options& o = scene_->options;
  if (o.imager) CountIfNotRendered(RequestId::Imager, o.imager->loc);
  if (std::isfinite(o.fStop) && o.projection != ProjectionKind::Perspective)
    CountNotRendered("DepthOfField with an orthographic camera", o.depthOfFieldLoc,
                     "a thin lens needs a perspective projection; everything is in focus");
  for (const NotRendered& n : skipped_)
    if (!n.laterRelease) sink_.Warning(n.first, n.Message());
  scene_->notRendered = std::move(skipped_);
  skipped_.clear();
  std::shared_ptr<const Scene> finished = std::move(scene_);
  scene_.reset();
  lightHandles_.clear();
  warnedThisRender_.clear();
  if (onWorldEnd_) onWorldEnd_(finished);
}

bool Context::Impl::TransformKey(const Request& r, size_t key, const Matrix4& base,
                                 Matrix4* out) {
  // Absolute requests inside the world are relative to world space.
  auto worldBase = [&]() {
    if (!scene_) return Matrix4();
    const auto& keys = cameraFromWorld_.keys;
    return keys[std::min(key, keys.size() - 1)];
  };
  switch (r.id) {
    case RequestId::Identity: *out = worldBase(); return true;
    case RequestId::Transform:
    case RequestId::ConcatTransform: {
      std::vector<float> m = ArgFloats(r, 0);
      if (m.size() != 16) {
        Error(r, Name(r.id) + " expects 16 numbers, got " + std::to_string(m.size()));
        return false;
      }
      Matrix4 matrix = Matrix4::FromRows(m.data());
      *out = matrix * (r.id == RequestId::Transform ? worldBase() : base);
      return true;
    }
    case RequestId::Perspective: {
      float fov = ArgFloat(r, 0);
      if (!(fov > 0.0f && fov < 180.0f)) {
        Error(r, "Perspective field of view must lie in (0, 180) degrees");
        return false;
      }
      *out = Matrix4::Perspective(fov) * base;
      return true;
    }
    case RequestId::Translate:
      *out = Matrix4::Translate(ArgFloat(r, 0), ArgFloat(r, 1), ArgFloat(r, 2)) * base;
      return true;
    case RequestId::Rotate: {
      double x = ArgFloat(r, 1), y = ArgFloat(r, 2), z = ArgFloat(r, 3);
      if (x == 0.0 && y == 0.0 && z == 0.0) {
        Error(r, "Rotate about a zero axis");
        return false;
      }
      *out = Matrix4::Rotate(ArgFloat(r, 0), x, y, z) * base;
      return true;
    }
    case RequestId::Scale:
      *out = Matrix4::Scale(ArgFloat(r, 0), ArgFloat(r, 1), ArgFloat(r, 2)) * base;
      return true;
    case RequestId::Skew: {
      Vec3 d1(ArgFloat(r, 1), ArgFloat(r, 2), ArgFloat(r, 3));
      Vec3 d2(ArgFloat(r, 4), ArgFloat(r, 5), ArgFloat(r, 6));
      double l1 = std::sqrt(d1.x * d1.x + d1.y * d1.y + d1.z * d1.z);
      double l2 = std::sqrt(d2.x * d2.x + d2.y * d2.y + d2.z * d2.z);
      if (!(l1 > 0.0) || !(l2 > 0.0)) {
        Error(r, "Skew with a zero direction");
        return false;
      }
      double between = std::acos(std::clamp((d1.x * d2.x + d1.y * d2.y + d1.z * d2.z) /
                                                 (l1 * l2), -1.0, 1.0)) * 180.0 / std::numbers::pi;
      double angle = ArgFloat(r, 0);
      if (angle >= between || angle <= between - 180.0) {
        Error(r, "Skew angle must lie between " + std::to_string(between - 180.0) + " and " +
                     std::to_string(between) + " degrees for these directions");
        return false;
      }
      *out = Matrix4::Skew(angle, d1, d2) * base;
      return true;
    }
    default: return false;
  }
}

void Context::Impl::ApplyTransform(const Request& r) {
  // Absolute requests take the camera's keys; relative ones keep the CTM's.
  bool absolute = r.id == RequestId::Identity || r.id == RequestId::Transform;
  MovingTransform result = absolute ? (scene_ ? cameraFromWorld_ : MovingTransform()) : transform_;
  for (size_t k = 0; k < result.keys.size(); ++k)
    if (!TransformKey(r, k, result.keys[k], &result.keys[k])) return;
  transform_ = std::move(result);
}

void Context::Impl::CoordSysTransform(const Request& r) {
  std::string name = ArgString(r, 0);
  if (name == "object" || name == "current" || name == "shader") return;
  if (name == "world" && scene_) {
    transform_ = cameraFromWorld_;
    return;
  }
  std::optional<Matrix4> m = CameraFromSpace(name);
  if (!m) {
    Error(r, "unknown coordinate system \"" + name + "\"");
    return;
  }
  transform_ = MovingTransform::Static(*m);
}

void Context::Impl::AddPrimitive(const RequestList& keys, const std::vector<float>& times,
                                 const Request& r) {
  if (!scene_) {
    Error(r, Name(r.id) + " outside WorldBegin/WorldEnd");
    return;
  }
  if (r.id == RequestId::Procedural && ArgFloats(r, 2).size() != 6) {
    Error(r, "Procedural expects a bound of 6 numbers");
    return;
  }
  CountIfNotRendered(r.id, r.loc);
  Primitive p;
  p.keys = keys;
  if (keys.size() > 1) p.times = times;
  p.attributes = attributes_;
  p.cameraFromObject = transform_;
  scene_->primitives.push_back(std::move(p));
}

void Context::Impl::ObjectInstance(const Request& r) {
  std::string key = HandleKey(r, 0);
  auto it = objects_.find(key);
  if (it == objects_.end()) {
    Error(r, "ObjectInstance of unknown object \"" + key + "\"");
    return;
  }
  if (!scene_) {
    Error(r, "ObjectInstance outside WorldBegin/WorldEnd");
    return;
  }
  if (replayDepth_ >= 64) {
    Error(r, "ObjectInstance nested too deeply (an object instancing itself?)");
    return;
  }
  std::shared_ptr<const RequestList> body = it->second;
  PushBlock(BlockKind::Attribute, r);
  blocks_.back().isInstance = true;
  size_t depth = blocks_.size();
  ++replayDepth_;
  for (const RequestPtr& request : *body) Handle(*request, &request);
  --replayDepth_;
  if (motion_) {
    sink_.Error(motion_->loc, "MotionBegin inside an object definition is not closed");
    FinishMotion();
  }
  while (blocks_.size() > depth) {
    Error(r, std::string(BeginName(blocks_.back().kind)) + " at " + Where(blocks_.back().loc) +
                 " is not closed inside the object definition");
    PopTop();
  }
  PopTop();
}

void Context::Impl::SetShader(const Request& r,
                              std::shared_ptr<const ShaderBinding> Attributes::*slot) {
  auto binding = std::make_shared<ShaderBinding>();
  binding->name = ArgString(r, 0);
  binding->params = ShaderParams(r);
  binding->cameraFromShader = AtOpen(transform_);
  binding->loc = r.loc;
  if (binding->name != "null" && !binding->name.empty()) CountIfNotRendered(r.id, r.loc);
  MutableAttributes().*slot = std::move(binding);
}

void Context::Impl::LightSource(const Request& r, bool isArea) {
  if (!scene_) {
    Error(r, Name(r.id) + " outside WorldBegin/WorldEnd");
    return;
  }
  Light light;
  light.handle = HandleKey(r, 1);
  light.shader.name = ArgString(r, 0);
  light.shader.params = ShaderParams(r);
  light.shader.cameraFromShader = AtOpen(transform_);
  light.shader.loc = r.loc;
  light.isArea = isArea;
  int index = static_cast<int>(scene_->lights.size());
  Attributes& a = MutableAttributes();
  auto pos = std::lower_bound(a.lights.begin(), a.lights.end(), index);
  a.lights.insert(pos, index);
  if (isArea) a.areaLight = index;
  light.attributes = attributes_;
  scene_->lights.push_back(std::move(light));
  lightHandles_[scene_->lights.back().handle] = index;
}

void Context::Impl::BasisRequest(const Request& r) {
  Basis bases[2];
  for (int k = 0; k < 2; ++k) {
    const rib::Arg& arg = r.args[2 * k];
    if (!arg.strings.empty()) {
      std::optional<Basis> b = StandardBasis(arg.strings[0]);
      if (!b) {
        Error(r, "unknown basis \"" + arg.strings[0] + "\"");
        return;
      }
      bases[k] = *b;
    } else {
      std::vector<float> m = ArgFloats(r, 2 * k);
      if (m.size() != 16) {
        Error(r, "Basis matrix needs 16 numbers, got " + std::to_string(m.size()));
        return;
      }
      bases[k].name.clear();
      bases[k].matrix = Matrix4::FromRows(m.data());
    }
    int step = ArgInt(r, 2 * k + 1);
    if (step < 1) {
      Error(r, "Basis step must be at least 1");
      return;
    }
    bases[k].step = step;
  }
  Attributes& a = MutableAttributes();
  a.uBasis = bases[0];
  a.vBasis = bases[1];
}

void Context::Impl::TrimCurve(const Request& r) {
  auto t = std::make_shared<TrimCurves>();
  t->curvesPerLoop = ArgInts(r, 0);
  t->order = ArgInts(r, 1);
  t->knot = ArgFloats(r, 2);
  t->min = ArgFloats(r, 3);
  t->max = ArgFloats(r, 4);
  t->n = ArgInts(r, 5);
  t->u = ArgFloats(r, 6);
  t->v = ArgFloats(r, 7);
  t->w = ArgFloats(r, 8);
  std::string error;
  if (!primitives::TrimRegion::Check(*t, &error)) {
    Error(r, "TrimCurve: " + error + "; the trim curves in force are unchanged");
    return;
  }
  MutableAttributes().trimCurves = std::move(t);
}

void Context::Impl::HandleOption(const Request& r) {
  Options& o = options_;
  switch (r.id) {
    case RequestId::Format: {
      int x = ArgInt(r, 0), y = ArgInt(r, 1);
      float aspect = ArgFloat(r, 2);
      if (x <= 0 || y <= 0) {
        Error(r, "Format resolution must be positive");
        return;
      }
      x = static_cast<int>(Bounded(r, "Format x resolution", static_cast<float>(x), 1.0f, kMaxResolution));
      y = static_cast<int>(Bounded(r, "Format y resolution", static_cast<float>(y), 1.0f, kMaxResolution));
      o.xResolution = x;
      o.yResolution = y;
      if (aspect > 0.0f)
        o.pixelAspectRatio = aspect;
      else
        Warning(r, "Format pixel aspect ratio must be positive; keeping " +
                       std::to_string(o.pixelAspectRatio));
      return;
    }
    case RequestId::FrameAspectRatio: {
      float a = ArgFloat(r, 0);
      if (!(a > 0.0f)) {
        Error(r, "FrameAspectRatio must be positive");
        return;
      }
      o.frameAspectRatio = a;
      return;
    }
    case RequestId::ScreenWindow: {
      Window w{ArgFloat(r, 0), ArgFloat(r, 1), ArgFloat(r, 2), ArgFloat(r, 3)};
      if (w.xMin == w.xMax || w.yMin == w.yMax) {
        Error(r, "ScreenWindow has zero width or height");
        return;
      }
      o.screenWindow = w;
      return;
    }
    case RequestId::CropWindow: {
      Window w{std::clamp(ArgFloat(r, 0), 0.0f, 1.0f), std::clamp(ArgFloat(r, 1), 0.0f, 1.0f),
               std::clamp(ArgFloat(r, 2), 0.0f, 1.0f), std::clamp(ArgFloat(r, 3), 0.0f, 1.0f)};
      if (!(w.xMin < w.xMax) || !(w.yMin < w.yMax)) {
        Error(r, "CropWindow is empty");
        return;
      }
      o.cropWindow = w;
      return;
    }
    case RequestId::Projection: {
      std::string name = ArgString(r, 0);
      if (name == "perspective") {
        float fov = o.fieldOfView;
        if (const rib::Parameter* p = r.Find("fov"); p && !p->floats.empty()) fov = p->floats[0];
        if (!(fov > 0.0f && fov < 180.0f)) {
          Error(r, "Projection \"perspective\" fov must lie in (0, 180) degrees");
          return;
        }
        o.projection = ProjectionKind::Perspective;
        o.fieldOfView = fov;
      } else if (name == "orthographic") {
        o.projection = ProjectionKind::Orthographic;
      } else if (name == "none" || name == "null" || name.empty()) {
        o.projection = ProjectionKind::None;
      } else {
        Error(r, "unknown projection \"" + name + "\"");
        return;
      }
      o.projectionParams = r.params;
      return;
    }
    case RequestId::Clipping: {
      float nearClip = ArgFloat(r, 0), farClip = ArgFloat(r, 1);
      if (!(nearClip >= kRiEpsilon) || !(farClip > nearClip)) {
        Error(r, "Clipping needs epsilon <= near < far");
        return;
      }
      o.nearClip = nearClip;
      o.farClip = farClip;
      return;
    }
    case RequestId::ClippingPlane: {
      Vec3 point(ArgFloat(r, 0), ArgFloat(r, 1), ArgFloat(r, 2));
      Vec3 normal(ArgFloat(r, 3), ArgFloat(r, 4), ArgFloat(r, 5));
      if (normal == Vec3(0.0)) {
        Error(r, "ClippingPlane with a zero normal");
        return;
      }
      const Matrix4 m = AtOpen(transform_);
      o.clippingPlanes.push_back({m.TransformPoint(point), m.TransformNormal(normal)});
      return;
    }
    case RequestId::DepthOfField:
      if (r.args.empty()) {
        o.fStop = std::numeric_limits<float>::infinity();
        return;
      }
      if (r.args.size() < 3) {
        Error(r, "DepthOfField expects fstop focallength focaldistance, or nothing");
        return;
      }
      if (!(ArgFloat(r, 0) > 0.0f) || !(ArgFloat(r, 1) > 0.0f) || !(ArgFloat(r, 2) > 0.0f)) {
        Error(r, "DepthOfField values must be positive");
        return;
      }
      o.fStop = ArgFloat(r, 0);
      o.focalLength = ArgFloat(r, 1);
      o.focalDistance = ArgFloat(r, 2);
      o.depthOfFieldLoc = r.loc;
      return;
    case RequestId::Shutter:
      if (ArgFloat(r, 1) < ArgFloat(r, 0)) {
        Error(r, "Shutter closes before it opens");
        return;
      }
      o.shutterOpen = ArgFloat(r, 0);
      o.shutterClose = ArgFloat(r, 1);
      return;
    case RequestId::PixelVariance:
      if (ArgFloat(r, 0) < 0.0f) {
        Error(r, "PixelVariance must not be negative");
        return;
      }
      o.pixelVariance = ArgFloat(r, 0);
      return;
    case RequestId::PixelSamples:
      if (!(ArgFloat(r, 0) >= 1.0f) || !(ArgFloat(r, 1) >= 1.0f)) {
        Error(r, "PixelSamples must be at least 1 in each direction");
        return;
      }
      o.xSamples = Bounded(r, "PixelSamples", ArgFloat(r, 0), 1.0f, kMaxPixelSamples);
      o.ySamples = Bounded(r, "PixelSamples", ArgFloat(r, 1), 1.0f, kMaxPixelSamples);
      return;
    case RequestId::PixelFilter:
      if (!(ArgFloat(r, 1) > 0.0f) || !(ArgFloat(r, 2) > 0.0f)) {
        Error(r, "PixelFilter widths must be positive");
        return;
      }
      o.pixelFilter = ArgString(r, 0);
      o.filterXWidth = Bounded(r, "PixelFilter width", ArgFloat(r, 1), 0.0f, kMaxFilterWidth);
      o.filterYWidth = Bounded(r, "PixelFilter width", ArgFloat(r, 2), 0.0f, kMaxFilterWidth);
      return;
    case RequestId::Exposure:
      if (!(ArgFloat(r, 1) > 0.0f)) {
        Error(r, "Exposure gamma must be positive");
        return;
      }
      o.gain = ArgFloat(r, 0);
      o.gamma = ArgFloat(r, 1);
      return;
    case RequestId::Imager: {
      std::string name = ArgString(r, 0);
      if (name.empty() || name == "null")
        o.imager.reset();
      else
        o.imager = ImagerBinding{name, ShaderParams(r), r.loc};
      return;
    }
    case RequestId::Quantize: {
      QuantizeSetting q{ArgInt(r, 1), ArgInt(r, 2), ArgInt(r, 3), ArgFloat(r, 4)};
      if (q.min > q.max || q.ditherAmplitude < 0.0f) {
        Error(r, "Quantize needs min <= max and a non-negative dither amplitude");
        return;
      }
      o.quantize[ArgString(r, 0)] = q;
      return;
    }
    case RequestId::Display: {
      Display d;
      d.name = ArgString(r, 0);
      d.type = ArgString(r, 1);
      d.mode = ArgString(r, 2);
      d.params = r.params;
      d.loc = r.loc;
      bool add = !d.name.empty() && d.name[0] == '+';
      if (add) d.name.erase(0, 1);
      if (d.name.empty() || d.mode.empty()) {
        Error(r, "Display needs a name and a mode");
        return;
      }
      for (size_t start = 0; start <= d.mode.size();) {
        size_t end = std::min(d.mode.find(',', start), d.mode.size());
        std::string item = d.mode.substr(start, end - start);
        item.erase(0, std::min(item.size(), item.find_first_not_of(' ')));
        item.erase(item.find_last_not_of(' ') + 1);
        auto it = declared_.find(item);
        if (it != declared_.end()) d.declared.insert(*it);
        start = end + 1;
      }
      FallBackToFileDisplay(r, &d);
      if (!add) o.displays.clear();
      o.displays.push_back(std::move(d));
      return;
    }
    case RequestId::DisplayChannel:
      o.displayChannels.push_back({ArgString(r, 0), r.params});
      return;
    case RequestId::Hider:
      if (!IsKnownCategory(r.id, ArgString(r, 0))) {
        KnownParams(r);  // warns
        return;
      }
      o.hider = ArgString(r, 0);
      o.hiderParams = KnownParams(r);
      return;
    case RequestId::ColorSamples: {
      std::vector<float> nRGB = ArgFloats(r, 0), RGBn = ArgFloats(r, 1);
      if (nRGB.empty() || nRGB.size() % 3 != 0 || nRGB.size() != RGBn.size()) {
        Error(r, "ColorSamples needs two matrices of n x 3 and 3 x n numbers");
        return;
      }
      o.colorSamples = static_cast<int>(nRGB.size() / 3);
      o.nRGB = std::move(nRGB);
      o.RGBn = std::move(RGBn);
      return;
    }
    case RequestId::RelativeDetail:
      if (!(ArgFloat(r, 0) > 0.0f)) {
        Error(r, "RelativeDetail must be positive");
        return;
      }
      o.relativeDetail = ArgFloat(r, 0);
      return;
    case RequestId::Option: {
      std::string category = ArgString(r, 0);
      for (const rib::Parameter& p : KnownParams(r)) {
        if (category == "limits" && (p.name == "bucketsize" || p.name == "gridsize")) {
          const float most = p.name == "gridsize" ? float(kMaxGridSize) : float(kMaxBucketSize);
          for (float v : p.floats) Bounded(r, "Option \"limits\" \"" + p.name + "\"", v, 1.0f, most);
          for (int v : p.ints) Bounded(r, "Option \"limits\" \"" + p.name + "\"", float(v), 1.0f, most);
        }
        if (category == "searchpath" && p.decl.type == rib::DataType::String &&
            !p.strings.empty()) {
          rib::Parameter expanded = p;
          std::string previous = o.user.String("searchpath", p.name, "");
          auto def = contextOptions_.defaultSearchPaths.find(p.name);
          std::string defaults =
              def == contextOptions_.defaultSearchPaths.end() ? std::string() : def->second;
          expanded.strings[0] = rib::ExpandSearchPath(p.strings[0], previous, defaults);
          o.user.Set(category, expanded);
        } else {
          o.user.Set(category, p);
        }
      }
      return;
    }
    case RequestId::Camera: {
      std::string name = ArgString(r, 0);
      WarnOnce(r, "Camera is recorded only as the coordinate system \"" + name + "\"");
      if (!IsStandardSpace(name)) named_[name] = AtOpen(transform_);
      return;
    }
    default: return;
  }
}

void Context::Impl::HandleAttribute(const Request& r) {
  switch (r.id) {
    case RequestId::Color:
    case RequestId::Opacity: {
      std::vector<float> v = ArgFloats(r, 0);
      Color c;
      int n = options_.colorSamples;
      if (v.size() == 3 && (n == 3 || options_.nRGB.empty())) {
        c = Color(v[0], v[1], v[2]);
      } else if (static_cast<int>(v.size()) == n && options_.nRGB.size() == v.size() * 3) {
        c = Color(0.0f);
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < 3; ++j) c[j] += v[i] * options_.nRGB[i * 3 + j];
      } else {
        Error(r, Name(r.id) + " expects " + std::to_string(n) + " values, got " +
                     std::to_string(v.size()));
        return;
      }
      (r.id == RequestId::Color ? MutableAttributes().color : MutableAttributes().opacity) = c;
      return;
    }
    case RequestId::TextureCoordinates: {
      Attributes& a = MutableAttributes();
      for (size_t i = 0; i < 8; ++i) a.textureCoordinates[i] = ArgFloat(r, i);
      return;
    }
    case RequestId::ShadingRate:
      if (!(ArgFloat(r, 0) > 0.0f)) {
        Error(r, "ShadingRate must be positive");
        return;
      }
      MutableAttributes().shadingRate = Bounded(r, "ShadingRate", ArgFloat(r, 0), kMinShadingRate, 1e30f);
      return;
    case RequestId::ShadingInterpolation: {
      std::string s = ArgString(r, 0);
      if (s == "constant")
        MutableAttributes().shadingInterpolation = ShadingInterpolation::Constant;
      else if (s == "smooth")
        MutableAttributes().shadingInterpolation = ShadingInterpolation::Smooth;
      else
        Error(r, "unknown ShadingInterpolation \"" + s + "\"");
      return;
    }
    case RequestId::Matte: MutableAttributes().matte = ArgInt(r, 0) != 0; return;
    case RequestId::Bound:
    case RequestId::Detail: {
      std::vector<float> v = ArgFloats(r, 0);
      if (v.size() != 6) {
        Error(r, Name(r.id) + " expects 6 numbers, got " + std::to_string(v.size()));
        return;
      }
      (r.id == RequestId::Bound ? MutableAttributes().bound : MutableAttributes().detail) =
          Bound3::FromRib(v.data());
      return;
    }
    case RequestId::DetailRange: {
      std::array<float, 4> d{ArgFloat(r, 0), ArgFloat(r, 1), ArgFloat(r, 2), ArgFloat(r, 3)};
      if (!(d[0] <= d[1] && d[1] <= d[2] && d[2] <= d[3])) {
        Error(r, "DetailRange values must not decrease");
        return;
      }
      MutableAttributes().detailRange = d;
      return;
    }
    case RequestId::GeometricApproximation:
      MutableAttributes().geometricApproximation[ArgString(r, 0)] = ArgFloat(r, 1);
      return;
    case RequestId::Orientation: {
      std::string s = ArgString(r, 0);
      Handedness current = HandednessOf(AtOpen(transform_));
      bool reversed;
      if (s == "outside")
        reversed = false;
      else if (s == "inside")
        reversed = true;
      else if (s == "lh")
        reversed = current != Handedness::Left;
      else if (s == "rh")
        reversed = current != Handedness::Right;
      else {
        Error(r, "unknown Orientation \"" + s + "\"");
        return;
      }
      MutableAttributes().orientationReversed = reversed;
      return;
    }
    case RequestId::ReverseOrientation: {
      Attributes& a = MutableAttributes();
      a.orientationReversed = !a.orientationReversed;
      return;
    }
    case RequestId::Sides: {
      int s = ArgInt(r, 0);
      if (s != 1 && s != 2) {
        Error(r, "Sides must be 1 or 2");
        return;
      }
      MutableAttributes().sides = s;
      return;
    }
    case RequestId::Attribute: {
      std::string category = ArgString(r, 0);
      rib::ParamList known = KnownParams(r);
      if (known.empty()) return;
      Attributes& a = MutableAttributes();
      for (const rib::Parameter& p : known) {
        if (category == "trimcurve" && p.name == "sense" &&
            (p.strings.size() != 1 || (p.strings[0] != "inside" && p.strings[0] != "outside"))) {
          Error(r, "Attribute \"trimcurve\" \"sense\" must be \"inside\" or \"outside\"; the sense in force is kept");
          continue;
        }
        a.user.Set(category, p);
      }
      return;
    }
    default: return;
  }
}

void Context::Impl::FallBackToFileDisplay(const Request& r, Display* d) {
  std::string type = d->type;
  for (char& ch : type) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (hider::FindDisplayType(type)) return;
  const hider::FileDisplay file = hider::FallbackFileDisplay(d->name);
  WarnOncePerRender(r, "Display \"" + d->name + "\": the display type \"" + d->type +
                           "\" is not one of this renderer's; the image is written as " +
                           file.formatName + " to " + file.name);
  d->type = file.type;
  d->name = file.name;
}

rib::ParamList Context::Impl::KnownParams(const Request& r) {
  const std::string category = ArgString(r, 0);
  const std::string what = Name(r.id) + " \"" + category + "\"";
  if (!IsKnownCategory(r.id, category)) {
    WarnOncePerRender(r, what + " is not known to this renderer; ignored");
    return {};
  }
  rib::ParamList known;
  for (const rib::Parameter& p : r.params) {
    if (!IsKnownParameter(r.id, category, p.name))
      WarnOncePerRender(
          r, what + ": parameter '" + p.name + "' is not known to this renderer; ignored");
    else if (!p.declared)
      WarnOncePerRender(r, what + ": parameter '" + p.name +
                               "' has no declaration; ignored (declare its type, as in "
                               "\"uniform float " + p.name + "\")");
    else
      known.push_back(p);
  }
  return known;
}

void Context::Impl::Dispatch(const Request& r, const RequestPtr* shared) {
  if (rib::IsLaterRelease(r.id)) {
    SkipLaterRelease(r);
    return;
  }
  if (IsGeometry(r.id)) {
    AddPrimitive({Share(r, shared)}, {}, r);
    return;
  }
  if (IsTransform(r.id)) {
    ApplyTransform(r);
    return;
  }
  if (IsOption(r.id)) {
    if (scene_) {
      Error(r, "option " + Name(r.id) + " inside the world block (begun at " +
                   Where(scene_->worldBegin) + ") is ignored");
      return;
    }
    HandleOption(r);
    return;
  }
  switch (r.id) {
    case RequestId::Declare:
      // The parser checks and applies declarations; kept here only to type
      // the arbitrary output variables a later Display names.
      declared_[ArgString(r, 0)] = ArgString(r, 1);
      return;
    case RequestId::version:
    case RequestId::ArchiveRecord: return;
    case RequestId::ErrorHandler: options_.errorHandler = ArgString(r, 0); return;
    case RequestId::FrameBegin:
      if (scene_) {
        Error(r, "FrameBegin inside the world block begun at " + Where(scene_->worldBegin));
        return;
      }
      if (InFrame()) {
        Error(r, "FrameBegin inside another frame");
        return;
      }
      PushBlock(BlockKind::Frame, r);
      if (!r.args.empty()) options_.frameNumber = ArgInt(r, 0);
      options_.inFrame = true;
      return;
    case RequestId::FrameEnd:
      if (scene_) {
        Error(r, "FrameEnd inside the world block begun at " + Where(scene_->worldBegin));
        WorldEnd(r);
      }
      EndBlock(BlockKind::Frame, r);
      skipped_.clear();  // what a frame without a world block held is for no render
      return;
    case RequestId::WorldBegin: WorldBegin(r); return;
    case RequestId::WorldEnd: WorldEnd(r); return;
    case RequestId::AttributeBegin: PushBlock(BlockKind::Attribute, r); return;
    case RequestId::AttributeEnd: EndBlock(BlockKind::Attribute, r); return;
    case RequestId::TransformBegin: PushBlock(BlockKind::Transform, r); return;
    case RequestId::TransformEnd: EndBlock(BlockKind::Transform, r); return;
    case RequestId::SolidBegin: {
      std::string op = ArgString(r, 0);
      if (op != "primitive" && op != "intersection" && op != "union" && op != "difference") {
        Error(r, "unknown SolidBegin operation \"" + op + "\"");
        return;
      }
      WarnOnce(r, "solid (CSG) operations are not implemented yet; solids render as plain "
                  "geometry");
      PushBlock(BlockKind::Solid, r);
      MutableAttributes().solidOperation = op;
      return;
    }
    case RequestId::SolidEnd: EndBlock(BlockKind::Solid, r); return;
    case RequestId::Color:
    case RequestId::Opacity:
    case RequestId::TextureCoordinates:
    case RequestId::ShadingRate:
    case RequestId::ShadingInterpolation:
    case RequestId::Matte:
    case RequestId::Bound:
    case RequestId::Detail:
    case RequestId::DetailRange:
    case RequestId::GeometricApproximation:
    case RequestId::Orientation:
    case RequestId::ReverseOrientation:
    case RequestId::Sides:
    case RequestId::Attribute: HandleAttribute(r); return;
    case RequestId::Surface: SetShader(r, &Attributes::surface); return;
    case RequestId::Displacement: SetShader(r, &Attributes::displacement); return;
    case RequestId::Atmosphere: SetShader(r, &Attributes::atmosphere); return;
    case RequestId::Interior: SetShader(r, &Attributes::interior); return;
    case RequestId::Exterior: SetShader(r, &Attributes::exterior); return;
    case RequestId::Deformation: SetShader(r, &Attributes::deformation); return;
    case RequestId::LightSource: LightSource(r, false); return;
    case RequestId::AreaLightSource: LightSource(r, true); return;
    case RequestId::Illuminate: {
      std::string key = HandleKey(r, 0);
      auto it = lightHandles_.find(key);
      if (it == lightHandles_.end()) {
        Error(r, "Illuminate of unknown light \"" + key + "\"");
        return;
      }
      Attributes& a = MutableAttributes();
      auto pos = std::lower_bound(a.lights.begin(), a.lights.end(), it->second);
      bool present = pos != a.lights.end() && *pos == it->second;
      if (ArgInt(r, 1) != 0 && !present) a.lights.insert(pos, it->second);
      if (ArgInt(r, 1) == 0 && present) a.lights.erase(pos);
      return;
    }
    case RequestId::Basis: BasisRequest(r); return;
    case RequestId::TrimCurve: TrimCurve(r); return;
    case RequestId::CoordinateSystem:
    case RequestId::ScopedCoordinateSystem: {
      std::string name = ArgString(r, 0);
      if (name.empty() || IsStandardSpace(name)) {
        Error(r, "cannot redefine the coordinate system \"" + name + "\"");
        return;
      }
      if (r.id == RequestId::ScopedCoordinateSystem) {
        Attributes& a = MutableAttributes();
        auto scoped = a.scopedSpaces ? std::make_shared<NamedSpaces>(*a.scopedSpaces)
                                     : std::make_shared<NamedSpaces>();
        (*scoped)[name] = AtOpen(transform_);
        a.scopedSpaces = std::move(scoped);
        return;
      }
      named_[name] = AtOpen(transform_);
      return;
    }
    case RequestId::CoordSysTransform: CoordSysTransform(r); return;
    case RequestId::ObjectBegin:
      recording_ = Recording{true, HandleKey(r, 0), r.loc, {}, 0};
      return;
    case RequestId::ObjectEnd: Error(r, "ObjectEnd without a matching ObjectBegin"); return;
    case RequestId::ObjectInstance: ObjectInstance(r); return;
    case RequestId::ArchiveBegin:
      recording_ = Recording{false, ArgString(r, 0), r.loc, {}, 0};
      return;
    case RequestId::ArchiveEnd: Error(r, "ArchiveEnd without a matching ArchiveBegin"); return;
    case RequestId::ReadArchive: {
      auto it = archives_.find(ArgString(r, 0));
      if (it == archives_.end()) {
        Warning(r, "ReadArchive \"" + ArgString(r, 0) +
                       "\" is not an inline archive; files are read by the parser");
        return;
      }
      if (replayDepth_ >= 64) {
        Error(r, "ReadArchive nested too deeply (an archive reading itself?)");
        return;
      }
      std::shared_ptr<const RequestList> body = it->second;
      ++replayDepth_;
      for (const RequestPtr& request : *body) Handle(*request, &request);
      --replayDepth_;
      return;
    }
    case RequestId::MotionBegin: {
      std::vector<float> times = ArgFloats(r, 0);
      if (times.empty()) {
        Error(r, "MotionBegin needs at least one time");
        return;
      }
      for (size_t i = 1; i < times.size(); ++i) {
        if (!(times[i] > times[i - 1])) {
          Error(r, "MotionBegin times must increase");
          return;
        }
      }
      motion_ = Motion{std::move(times), r.loc, {}};
      return;
    }
    case RequestId::MotionEnd: Error(r, "MotionEnd without a matching MotionBegin"); return;
    case RequestId::MakeTexture:
    case RequestId::MakeLatLongEnvironment:
    case RequestId::MakeCubeFaceEnvironment:
    case RequestId::MakeShadow:
      if (contextOptions_.makeTextures) MakeTextureRequest(r, sink_);
      return;
    case RequestId::MakeBump: WarnOnce(r, Name(r.id) + " is not implemented yet"); return;
    default: WarnOnce(r, Name(r.id) + " is not implemented yet"); return;
  }
}

Context::Context(rib::DiagnosticSink& sink, SceneCallback onWorldEnd, ContextOptions options)
    : impl_(std::make_unique<Impl>(sink, std::move(onWorldEnd), std::move(options))) {}

Context::~Context() = default;

void Context::Handle(const rib::Request& request) { impl_->Handle(request, nullptr); }
const Options& Context::CurrentOptions() const { return impl_->CurrentOptions(); }
const Attributes& Context::CurrentAttributes() const { return impl_->CurrentAttributes(); }
const MovingTransform& Context::CurrentTransform() const { return impl_->CurrentTransform(); }
std::optional<Matrix4> Context::CameraFromSpace(std::string_view space) const {
  return impl_->CameraFromSpace(space);
}
bool Context::InWorld() const { return impl_->InWorld(); }
void Context::Finish() { impl_->Finish(); }
int Context::BlockDepth() const { return impl_->BlockDepth(); }

}  // namespace reyes

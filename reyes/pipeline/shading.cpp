#include "reyes/pipeline/shading.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "rib/searchpath.h"
#include "slvm/compiler/find_shader.h"

namespace reyes {
namespace {

using slvm::BaseType;
using slvm::Program;
using slvm::Register;
using slvm::vm::Mat4;
using slvm::vm::ShaderInstance;

Mat4 ToMat4(const Matrix4& m) {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r(i, j) = static_cast<float>(m(i, j));
  return r;
}

/// Transforms the triples of values (3 floats each) of a point-like type.
void TransformTriples(BaseType base, const Matrix4& m, std::vector<float>& values) {
  const Matrix4 nm = base == BaseType::Normal ? m.Inverse().Transposed() : m;
  for (size_t k = 0; k + 2 < values.size(); k += 3) {
    double x = values[k], y = values[k + 1], z = values[k + 2];
    double r[3];
    for (int c = 0; c < 3; ++c) {
      r[c] = x * nm(0, c) + y * nm(1, c) + z * nm(2, c);
      if (base == BaseType::Point) r[c] += nm(3, c);
    }
    if (base == BaseType::Point) {
      double w = x * m(0, 3) + y * m(1, 3) + z * m(2, 3) + m(3, 3);
      if (w != 0.0 && w != 1.0)
        for (double& v : r) v /= w;
    }
    for (int c = 0; c < 3; ++c) values[k + c] = static_cast<float>(r[c]);
  }
}

}  // namespace

// ---- ShaderLibrary ----

ShaderLibrary::ShaderLibrary(const Options& options, rib::DiagnosticSink& sink) : sink_(sink) {
  dirs_ = rib::SplitSearchPath(options.SearchPath("shader"));
  if (dirs_.empty()) dirs_.push_back(".");
}

std::shared_ptr<const slvm::vm::Shader> ShaderLibrary::Load(const std::string& name, std::string* error) {
  Program prog;
  std::string base;
  if (!slvm::compiler::FindShader(name, dirs_, prog, &base, error)) return nullptr;
  std::string why;
  std::shared_ptr<const slvm::vm::Shader> s = slvm::vm::Shader::Create(std::move(prog), &why);
  if (!s) *error = "cannot prepare " + base + ": " + why;
  return s;
}

std::shared_ptr<const slvm::vm::Shader> ShaderLibrary::Find(const std::string& name,
                                                            const rib::Location& loc) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = shaders_.find(name);
  if (it != shaders_.end()) return it->second;
  std::string error;
  std::shared_ptr<const slvm::vm::Shader> s = Load(name, &error);
  shaders_[name] = s;
  if (!s) sink_.Error(loc, "shader \"" + name + "\": " + error + "; using the built-in fallback shading");
  return s;
}

// ---- OnceReporter ----

void OnceReporter::Warning(const rib::Location& loc, const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (seen_.insert(message).second) sink_.Warning(loc, message);
}

void OnceReporter::Error(const rib::Location& loc, const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (seen_.insert(message).second) sink_.Error(loc, message);
}

// ---- instances ----

ShaderInstance MakeInstance(std::shared_ptr<const slvm::vm::Shader> shader, const ShaderBinding& binding,
                            OnceReporter& report) {
  ShaderInstance inst(shader);
  inst.currentToShader = ToMat4(binding.cameraFromShader.Inverse());
  const Program& prog = shader->program();
  for (const rib::Parameter& p : binding.params) {
    int idx = prog.FindParameter(p.name);
    if (idx < 0) {
      report.Warning(binding.loc, "shader \"" + binding.name + "\" has no parameter \"" + p.name +
                                      "\"; the value is ignored");
      continue;
    }
    const Register& reg = prog.registers[static_cast<size_t>(prog.parameters[static_cast<size_t>(idx)].reg)];
    const int count = std::max(1, reg.type.arrayLen);
    if (reg.type.base == BaseType::String) {
      if (p.strings.empty()) {
        report.Warning(binding.loc, "shader \"" + binding.name + "\": parameter \"" + p.name +
                                        "\" needs a string; the value is ignored");
        continue;
      }
      std::vector<std::string> strings = p.strings;
      strings.resize(static_cast<size_t>(count), strings.back());
      inst.SetString(p.name, std::move(strings));
      continue;
    }
    std::vector<float> floats = p.floats;
    if (floats.empty())
      for (int i : p.ints) floats.push_back(static_cast<float>(i));
    const size_t need = static_cast<size_t>(reg.type.Components() * count);
    if (need == 0) continue;
    if (floats.size() == 1 && need == 3) floats.assign(3, floats[0]);
    if (floats.size() != need) {
      report.Warning(binding.loc, "shader \"" + binding.name + "\": parameter \"" + p.name + "\" needs " +
                                      std::to_string(need) + " values, got " +
                                      std::to_string(floats.size()) + "; the value is ignored");
      continue;
    }
    const BaseType b = reg.type.base;
    if (b == BaseType::Point || b == BaseType::Vector || b == BaseType::Normal)
      TransformTriples(b, binding.cameraFromShader, floats);
    inst.Set(p.name, std::move(floats));
  }
  return inst;
}

void PrimitiveShading::AddFields(GridFields& fields) const {
  fields.Add(GridField::P).Add(GridField::N).Add(GridField::Ng).Add(GridField::Cs).Add(GridField::Os);
  std::vector<std::string> names;
  auto add = [&](const ShaderInstance* inst) {
    if (!inst || !inst->shader) return;
    const Program& prog = inst->shader->program();
    for (const std::string& g : prog.globalsRead) {
      if (g == "dPdu") fields.Add(GridField::dPdu);
      else if (g == "dPdv") fields.Add(GridField::dPdv);
      else if (g == "u") fields.Add(GridField::u);
      else if (g == "v") fields.Add(GridField::v);
      else if (g == "du") fields.Add(GridField::du);
      else if (g == "dv") fields.Add(GridField::dv);
      else if (g == "s") fields.Add(GridField::s);
      else if (g == "t") fields.Add(GridField::t);
    }
    if (prog.needsDerivatives)
      fields.Add(GridField::u).Add(GridField::v).Add(GridField::du).Add(GridField::dv);
    for (const slvm::Parameter& p : prog.parameters) {
      const std::string& n = prog.registers[static_cast<size_t>(p.reg)].name;
      if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
    }
  };
  add(surface);
  add(displacement);
  add(atmosphere);
  for (const ShaderInstance* l : lights) add(l);
  if (!names.empty()) {
    fields.Add(GridField::Variables);
    for (std::string& n : names) fields.variables.push_back(std::move(n));
  }
}

// ---- SceneServices ----

bool SceneServices::CurrentToSpace(std::string_view space, float, Mat4& m) {
  if (space == "current" || space == "camera") {
    m = Mat4::Identity();
    return true;
  }
  std::optional<Matrix4> r = scene_.spaces.FromCamera(space, local);
  if (!r) return false;
  m = ToMat4(*r);
  return true;
}

void SceneServices::Clipping(float& hither, float& yon) {
  hither = scene_.options.nearClip;
  yon = scene_.options.farClip;
}

bool SceneServices::Texture(std::string_view name, const slvm::vm::TextureParams& params, const float st[8],
                            int nchannels, float* out) {
  if (!textures_) return RendererServices::Texture(name, params, st, nchannels, out);
  return textures_->Texture(name, params, st, nchannels, out);
}

bool SceneServices::Environment(std::string_view name, const slvm::vm::TextureParams& params, const float dirs[12],
                                int nchannels, float* out) {
  if (!textures_) return RendererServices::Environment(name, params, dirs, nchannels, out);
  return textures_->Environment(name, params, dirs, nchannels, out);
}

bool SceneServices::Shadow(std::string_view name, const slvm::vm::TextureParams& params, const float pts[12],
                           int nchannels, float* out) {
  Mat4 toWorld;
  if (!textures_ || !CurrentToSpace("world", Time(), toWorld))
    return RendererServices::Shadow(name, params, pts, nchannels, out);
  float world[12];
  slvm::texture::PointsToWorld(toWorld, pts, world);
  return textures_->Shadow(name, params, world, nchannels, out);
}

bool SceneServices::TextureInfo(std::string_view name, std::string_view dataname, slvm::vm::QueryValue& out) {
  return textures_ && textures_->TextureInfo(name, dataname, out);
}

namespace {

/// A float answer (an array of that many floats when there are several); true.
bool FloatAnswer(slvm::vm::QueryValue& out, std::vector<float> values) {
  const int count = static_cast<int>(values.size());
  out.type = slvm::Type(BaseType::Float, count > 1 ? count : 0);
  out.floats = std::move(values);
  return true;
}

/// A string answer; true.
bool StringAnswer(slvm::vm::QueryValue& out, std::string value) {
  out.type = slvm::Type(BaseType::String);
  out.strings = {std::move(value)};
  return true;
}

/// The answer of a stored Option/Attribute parameter, typed as declared
/// (integers as floats; values as given, in no particular space).
bool ParameterAnswer(const rib::Parameter* p, slvm::vm::QueryValue& out) {
  if (!p) return false;
  BaseType base = BaseType::Float;
  switch (p->decl.type) {
    case rib::DataType::Float:
    case rib::DataType::Integer: base = BaseType::Float; break;
    case rib::DataType::String: base = BaseType::String; break;
    case rib::DataType::Point: base = BaseType::Point; break;
    case rib::DataType::Vector: base = BaseType::Vector; break;
    case rib::DataType::Normal: base = BaseType::Normal; break;
    case rib::DataType::Color: base = BaseType::Color; break;
    case rib::DataType::Matrix: base = BaseType::Matrix; break;
    case rib::DataType::HPoint: return false;
  }
  const int elements = std::max(1, p->decl.arraySize);
  out.type = slvm::Type(base, p->decl.isArray || elements > 1 ? elements : 0);
  if (base == BaseType::String) {
    out.strings = p->strings;
    return !out.strings.empty();
  }
  if (p->decl.type == rib::DataType::Integer) {
    out.floats.assign(p->ints.begin(), p->ints.end());
  } else {
    out.floats = p->floats;
  }
  return !out.floats.empty();
}

/// "category:name" split at the first colon; false without one.
bool SplitQuery(std::string_view name, std::string_view* category, std::string_view* rest) {
  size_t colon = name.find(':');
  if (colon == std::string_view::npos) return false;
  *category = name.substr(0, colon);
  *rest = name.substr(colon + 1);
  return true;
}

}  // namespace

bool SceneServices::Attribute(std::string_view name, slvm::vm::QueryValue& out) {
  if (!attributes) return false;
  const Attributes& a = *attributes;
  if (name == "ShadingRate") return FloatAnswer(out, {a.shadingRate});
  if (name == "Sides") return FloatAnswer(out, {static_cast<float>(a.sides)});
  if (name == "Matte") return FloatAnswer(out, {a.matte ? 1.0f : 0.0f});
  if (name == "GeometricApproximation") name = "GeometricApproximation:flatness";
  std::string_view category, rest;
  if (!SplitQuery(name, &category, &rest)) return false;
  if (category == "GeometricApproximation") {
    auto it = a.geometricApproximation.find(rest);
    if (it == a.geometricApproximation.end()) return false;
    return FloatAnswer(out, {it->second});
  }
  if (category == "displacementbound") {
    DisplacementBound db = a.GetDisplacementBound();
    if (rest == "sphere") return FloatAnswer(out, {db.sphere});
    if (rest == "coordinatesystem") return StringAnswer(out, db.coordinateSystem);
    return false;
  }
  if (category == "identifier" && rest == "name") return StringAnswer(out, a.Identifier());
  return ParameterAnswer(a.user.Find(category, rest), out);
}

bool SceneServices::Option(std::string_view name, slvm::vm::QueryValue& out) {
  const Options& o = scene_.options;
  if (name == "Format")
    return FloatAnswer(out, {static_cast<float>(o.xResolution), static_cast<float>(o.yResolution), o.pixelAspectRatio});
  if (name == "FrameAspectRatio") return FloatAnswer(out, {static_cast<float>(o.FrameAspect())});
  if (name == "CropWindow")
    return FloatAnswer(out, {static_cast<float>(o.cropWindow.xMin), static_cast<float>(o.cropWindow.xMax),
                             static_cast<float>(o.cropWindow.yMin), static_cast<float>(o.cropWindow.yMax)});
  if (name == "DepthOfField") return FloatAnswer(out, {o.fStop, o.focalLength, o.focalDistance});
  if (name == "Shutter") return FloatAnswer(out, {o.shutterOpen, o.shutterClose});
  if (name == "Clipping") return FloatAnswer(out, {o.nearClip, o.farClip});
  std::string_view category, rest;
  if (!SplitQuery(name, &category, &rest)) return false;
  return ParameterAnswer(o.user.Find(category, rest), out);
}

void SceneServices::Print(std::string_view text) {
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
}

void SceneServices::Warning(std::string_view text) { report_.Warning(scene_.worldBegin, std::string(text)); }

// ---- GridShader ----

namespace {

/// dP/du ^ dP/dv of the grid's P by differences (central inside, one-sided
/// at the edges, as the interpreter's Du/Dv and calculatenormal take them),
/// with the parametric spacings du and dv of the grid (1 when not diced),
/// negated when the orientation says so.
void NormalsByDifferences(const float* P, int nu, int nv, float du, float dv, bool flip, float* N) {
  const int row = nu + 1, n = (nu + 1) * (nv + 1);
  const float su = du > 0.0f ? du : 1.0f, sv = dv > 0.0f ? dv : 1.0f;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const int i0 = std::max(0, i - 1), i1 = std::min(nu, i + 1);
      const int j0 = std::max(0, j - 1), j1 = std::min(nv, j + 1);
      const float ku = i1 > i0 ? 1.0f / (static_cast<float>(i1 - i0) * su) : 0.0f;
      const float kv = j1 > j0 ? 1.0f / (static_cast<float>(j1 - j0) * sv) : 0.0f;
      float a[3], b[3];
      for (int c = 0; c < 3; ++c) {
        a[c] = (P[c * n + j * row + i1] - P[c * n + j * row + i0]) * ku;
        b[c] = (P[c * n + j1 * row + i] - P[c * n + j0 * row + i]) * kv;
      }
      float x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0];
      if (flip) {
        x = -x;
        y = -y;
        z = -z;
      }
      const int k = j * row + i;
      N[k] = x;
      N[n + k] = y;
      N[2 * n + k] = z;
    }
}

bool Writes(const ShaderInstance& inst, const char* global) {
  const auto& w = inst.shader->program().globalsWritten;
  return std::binary_search(w.begin(), w.end(), std::string(global));
}

/// A copy of inst with parameters set from the grid's primitive variables of the same names.
bool WithVariables(const ShaderInstance& inst, const Grid& grid, ShaderInstance& out) {
  if (grid.variables.empty()) return false;
  const Program& prog = inst.shader->program();
  bool any = false;
  const int n = grid.VertexCount();
  for (const GridVariable& var : grid.variables) {
    int idx = prog.FindParameter(var.name);
    if (idx < 0) continue;
    const Register& reg = prog.registers[static_cast<size_t>(prog.parameters[static_cast<size_t>(idx)].reg)];
    if (!any) out = inst;
    if (reg.type.base == BaseType::String) {
      if (!var.strings.empty()) {
        out.SetString(var.name, var.strings);
        any = true;
      }
      continue;
    }
    const int comps = reg.type.Components() * std::max(1, reg.type.arrayLen);
    if (comps != var.components || comps == 0) continue;
    std::vector<float> floats;
    if (var.uniform || !reg.varying) {
      floats.resize(static_cast<size_t>(comps));
      for (int c = 0; c < comps; ++c) floats[static_cast<size_t>(c)] = var.Plane(c, n)[0];
    } else {
      floats.assign(var.data.begin(), var.data.begin() + static_cast<ptrdiff_t>(comps) * n);
    }
    out.Set(var.name, std::move(floats));
    any = true;
  }
  return any;
}

}  // namespace

bool GridShader::Shade(Grid& grid, const PrimitiveShading& ps, bool perspective, double bound) {
  using slvm::vm::ShadingGrid;
  ShadingGrid& g = grid_;
  const int n = grid.VertexCount();
  const size_t bytes3 = static_cast<size_t>(3 * n) * sizeof(float);
  services_.local.cameraFromObject = ps.cameraFromObject;
  services_.local.scoped = ps.scoped;
  services_.local.cameraFromShader = ps.cameraFromObject;  // "shader" space is the interpreter's
  services_.attributes = ps.attributes;
  g.Begin(grid.nu + 1, grid.nv + 1);
  g.options.flipNormals = ps.flipNormals;
  auto copy1 = [&](const char* name, const std::vector<float>& src) {
    if (src.size() >= static_cast<size_t>(n)) std::memcpy(g.Global(name), src.data(), static_cast<size_t>(n) * sizeof(float));
  };
  auto copy3 = [&](const char* name, const std::vector<float>& src) {
    if (src.size() >= static_cast<size_t>(3 * n)) std::memcpy(g.Global(name), src.data(), bytes3);
  };
  copy3("P", grid.P);
  copy3("N", grid.N.size() >= static_cast<size_t>(3 * n) ? grid.N : grid.Ng);
  copy3("Ng", grid.Ng.size() >= static_cast<size_t>(3 * n) ? grid.Ng : grid.N);
  copy3("dPdu", grid.dPdu);
  copy3("dPdv", grid.dPdv);
  copy1("u", grid.u);
  copy1("v", grid.v);
  copy1("du", grid.du);
  copy1("dv", grid.dv);
  copy1("s", grid.s);
  copy1("t", grid.t);
  float* Cs = g.Global("Cs");
  float* Os = g.Global("Os");
  for (int k = 0; k < 3 * n; ++k) {
    Cs[k] = grid.Cs.size() >= static_cast<size_t>(3 * n) ? grid.Cs[static_cast<size_t>(k)] : 1.0f;
    Os[k] = grid.Os.size() >= static_cast<size_t>(3 * n) ? grid.Os[static_cast<size_t>(k)] : 1.0f;
  }
  g.Global("E");  // the eye at the origin
  g.Global("time")[0] = ps.time;
  g.Global("dtime")[0] = ps.dtime;
  if (ps.closeFromOpen && ps.dtime > 0.0f && grid.P.size() >= static_cast<size_t>(3 * n)) {
    float* v = g.Global("dPdtime");
    const Matrix4& m = *ps.closeFromOpen;
    for (int k = 0; k < n; ++k) {
      const Vec3 p(grid.P[static_cast<size_t>(k)], grid.P[static_cast<size_t>(n + k)], grid.P[static_cast<size_t>(2 * n + k)]);
      const Vec3 d = (m.TransformPoint(p) - p) / double(ps.dtime);
      v[k] = static_cast<float>(d.x);
      v[n + k] = static_cast<float>(d.y);
      v[2 * n + k] = static_cast<float>(d.z);
    }
  }
  float* I = g.Global("I");
  const float* P = g.Global("P");
  if (perspective) {
    std::memcpy(I, P, bytes3);
  } else {
    std::memset(I, 0, static_cast<size_t>(2 * n) * sizeof(float));
    std::memcpy(I + 2 * n, P + 2 * n, static_cast<size_t>(n) * sizeof(float));
  }
  g.Global("Ci");
  std::memcpy(g.Global("Oi"), Os, bytes3);
  g.SetSurface(ps.surface);
  g.SetDisplacement(ps.displacement);
  g.SetAtmosphere(ps.atmosphere);
  g.SetLights(ps.lights);

  ShaderInstance local;
  auto run = [&](const ShaderInstance* inst) {
    if (!inst) return;
    const ShaderInstance* use = WithVariables(*inst, grid, local) ? &local : inst;
    std::string error;
    if (!g.Run(*use, &error))
      report_.Warning(scene_.worldBegin, "shader \"" + inst->shader->program().name + "\" failed: " + error);
  };

  bool violated = false;
  if (ps.displacement) {
    run(ps.displacement);
    const float* Pd = g.Global("P");
    if (bound >= 0.0 && grid.P.size() >= static_cast<size_t>(3 * n)) {
      const double limit = bound * (1.0 + 1e-4) + 1e-6;
      for (int k = 0; k < n && !violated; ++k) {
        double dx = Pd[k] - grid.P[static_cast<size_t>(k)], dy = Pd[n + k] - grid.P[static_cast<size_t>(n + k)],
               dz = Pd[2 * n + k] - grid.P[static_cast<size_t>(2 * n + k)];
        violated = dx * dx + dy * dy + dz * dz > limit * limit;
      }
    }
    if (grid.P.size() >= static_cast<size_t>(3 * n)) std::memcpy(grid.P.data(), Pd, bytes3);
    if (Writes(*ps.displacement, "P")) {
      // The displaced surface has its own geometric normal: Ng from the
      // derivatives of the new P, oriented like the undisplaced one; N
      // follows it unless the shader set N itself.
      const float du = grid.du.empty() ? 0.0f : grid.du[0], dv = grid.dv.empty() ? 0.0f : grid.dv[0];
      float* Ng = g.Global("Ng");
      NormalsByDifferences(Pd, grid.nu, grid.nv, du, dv, ps.flipNormals, Ng);
      if (!Writes(*ps.displacement, "N")) std::memcpy(g.Global("N"), Ng, bytes3);
      if (grid.Ng.size() >= static_cast<size_t>(3 * n)) std::memcpy(grid.Ng.data(), Ng, bytes3);
    }
    if (grid.N.size() >= static_cast<size_t>(3 * n)) std::memcpy(grid.N.data(), g.Global("N"), bytes3);
    if (perspective) {
      std::memcpy(I, Pd, bytes3);
    } else {
      std::memcpy(I + 2 * n, Pd + 2 * n, static_cast<size_t>(n) * sizeof(float));
    }
  }
  if (ps.surface) run(ps.surface);
  if (ps.atmosphere) run(ps.atmosphere);
  return violated;
}

void GridShader::CopyColors(hider::ShadedGridStorage& out) {
  const int n = grid_.Size();
  const float* Ci = grid_.Global("Ci");
  const float* Oi = grid_.Global("Oi");
  for (int c = 0; c < 3; ++c) {
    std::memcpy(out.ci[c].data(), Ci + c * n, static_cast<size_t>(n) * sizeof(float));
    std::memcpy(out.oi[c].data(), Oi + c * n, static_cast<size_t>(n) * sizeof(float));
  }
}

bool GridShader::FetchAov(const std::string& name, int components, const PrimitiveShading& ps, float* dst) {
  const int n = grid_.Size();
  slvm::vm::ValueView view;
  for (const ShaderInstance* inst : {ps.atmosphere, ps.surface, ps.displacement}) {
    if (!inst || !inst->shader) continue;
    const Program& prog = inst->shader->program();
    const int idx = prog.FindParameter(name);
    if (idx < 0 || !prog.registers[static_cast<size_t>(prog.parameters[static_cast<size_t>(idx)].reg)].output)
      continue;
    view = grid_.Parameter(*inst, name);
    if (view.f) break;
  }
  if (!view.f && grid_.HasGlobal(name)) view = grid_.GlobalView(name);
  if (!view.f || view.type.IsArray()) return false;
  const int have = view.type.Components();
  if (have < 1) return false;
  for (int c = 0; c < components; ++c)
    for (int k = 0; k < n; ++k) dst[static_cast<size_t>(c) * static_cast<size_t>(n) + static_cast<size_t>(k)] =
        view.At(k, std::min(c, have - 1));
  return true;
}

}  // namespace reyes

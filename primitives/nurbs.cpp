#include "primitives/nurbs.h"

#include <algorithm>
#include <cmath>

#include "primitives/nurbs_basis.h"
#include "primitives/parametric.h"
#include "primitives/trim.h"

namespace primitives {
namespace {

using reyes::Vec4;

// The control net and knots of one NuPatch, shared by its pieces.
struct NurbsData {
  int nu = 0, nv = 0;  // control points
  int pu = 1, pv = 1;  // degrees (order - 1)
  std::vector<double> uk, vk;
  std::vector<Vec4> control;  // object space, homogeneous, u fastest
  ParamRange domain;          // [umin, umax] x [vmin, vmax]
  // The piece parameters: [0, ub.size() - 1] along u, one unit per
  // non-empty span of [umin, umax]; ub holds umin, the distinct knots
  // inside, umax (likewise vb).
  std::vector<double> ub, vb;
  int uSegments = 1, vSegments = 1;
  bool vertexStencils = true;  // uorder * vorder <= kMaxStencilItems
  std::shared_ptr<const TrimRegion> trim;

  const Vec4& Control(int i, int j) const { return control[static_cast<size_t>(j) * nu + i]; }
};

// The knot value of piece parameter x (exactly the breakpoint at integers).
double KnotOf(const std::vector<double>& b, double x) {
  const int spans = static_cast<int>(b.size()) - 1;
  const double f = std::floor(x);
  const int i = f <= 0.0 ? 0 : f >= spans - 1 ? spans - 1 : static_cast<int>(f);
  const double local = x - i;
  if (local == 0.0) return b[static_cast<size_t>(i)];
  if (local == 1.0) return b[static_cast<size_t>(i) + 1];
  return b[static_cast<size_t>(i)] + local * (b[static_cast<size_t>(i) + 1] - b[static_cast<size_t>(i)]);
}

// umin, the distinct knots strictly inside (umin, umax), umax.
std::vector<double> Breakpoints(const std::vector<double>& t, double lo, double hi) {
  std::vector<double> b{lo};
  for (double x : t)
    if (x > b.back() && x < hi) b.push_back(x);
  b.push_back(hi);
  return b;
}

// The non-empty spans [a, b] of knots t (degree p, n points) a range [x0, x1]
// meets, with the part of the range in each; a range ending on a knot also
// holds the point x1 of the span starting there (that span evaluates it).
struct SpanPart {
  int m;
  double a, b;
};
std::vector<SpanPart> SpansOf(const std::vector<double>& t, int n, int p, double x0, double x1) {
  std::vector<SpanPart> out;
  const int first = FindSpan(t.data(), n, p, x0), last = FindSpan(t.data(), n, p, x1);
  for (int m = first; m <= last; ++m) {
    if (!(t[m] < t[m + 1])) continue;
    const double a = std::max(x0, t[m]), b = std::min(x1, t[m + 1]);
    if (a <= b) out.push_back({m, a, b});
  }
  return out;
}

class NurbsSurface final : public ParametricSurface {
 public:
  NurbsSurface(std::shared_ptr<const SurfaceShared> shared, std::shared_ptr<const NurbsData> data,
               const ParamRange& range)
      : ParametricSurface(std::move(shared), range), data_(std::move(data)) {
    if (data_->trim) {
      const ParamRange k = KnotRange();
      cover_ = data_->trim->Classify(k.u0, k.u1, k.v0, k.v1);
    }
  }

  Bound3 Bound() const override {
    if (cover_ == TrimRegion::Cover::Removed) return Bound3();  // wholly trimmed away: culled
    const NurbsData& d = *data_;
    const Matrix4& cameraFromObject = shared_->setup.cameraFromObject;
    Bound3 bound;
    const ParamRange k = KnotRange();
    const std::vector<SpanPart> uSpans = SpansOf(d.uk, d.nu, d.pu, k.u0, k.u1);
    const std::vector<SpanPart> vSpans = SpansOf(d.vk, d.nv, d.pv, k.v0, k.v1);
    std::vector<Vec4> rows(static_cast<size_t>(d.pv + 1) * (d.pu + 1)), line(kMaxNurbsOrder + 1),
        bezier(kMaxNurbsOrder + 1);
    for (const SpanPart& vs : vSpans)
      for (const SpanPart& us : uSpans) {
        // Bezier points of the sub-patch: each row of the span's net along u, then the columns along v.
        for (int b = 0; b <= d.pv; ++b) {
          for (int a = 0; a <= d.pu; ++a) line[a] = d.Control(us.m - d.pu + a, vs.m - d.pv + b);
          SpanBezier(d.uk.data(), us.m, d.pu, line.data(), us.a, us.b, &rows[static_cast<size_t>(b) * (d.pu + 1)]);
        }
        for (int a = 0; a <= d.pu; ++a) {
          for (int b = 0; b <= d.pv; ++b) line[b] = rows[static_cast<size_t>(b) * (d.pu + 1) + a];
          SpanBezier(d.vk.data(), vs.m, d.pv, line.data(), vs.a, vs.b, bezier.data());
          for (int b = 0; b <= d.pv; ++b) {
            const Vec4& h = bezier[b];
            bound.Extend(cameraFromObject.TransformPoint(Vec3(h) / h.w));
          }
        }
      }
    return Padded(bound);
  }

  void Dice(int nu, int nv, const GridFields& wanted, Grid& out) const override {
    if (cover_ != TrimRegion::Cover::Partial) {
      ParametricSurface::Dice(nu, nv, wanted, out);
      return;
    }
    // The hider tests each covered sample's (u, v) against the trim region.
    GridFields fields = wanted;
    fields.Add(GridField::u).Add(GridField::v);
    ParametricSurface::Dice(nu, nv, fields, out);
    out.mask = data_->trim;
  }

 protected:
  double DomainU() const override { return static_cast<double>(data_->ub.size() - 1); }
  double DomainV() const override { return static_cast<double>(data_->vb.size() - 1); }
  double ShaderU(double param) const override { return KnotOf(data_->ub, param); }
  double ShaderV(double param) const override { return KnotOf(data_->vb, param); }
  double ShaderStepU(int n) const override { return (ShaderU(range_.u1) - ShaderU(range_.u0)) / n; }
  double ShaderStepV(int n) const override { return (ShaderV(range_.v1) - ShaderV(range_.v0)) / n; }

  // Derivatives come back along the knot parameters divided by DomainU()
  // and DomainV(): the base scales them by those, leaving the exact dP/du
  // and dP/dv of the knot-space parameters the shaders see.
  void EvaluateGeometry(const double* s, const double* t, size_t n, Vec3* P, Vec3* dPdu,
                        Vec3* dPdv) const override {
    const NurbsData& d = *data_;
    const Matrix4& cameraFromObject = shared_->setup.cameraFromObject;
    const double scaleU = 1.0 / DomainU(), scaleV = 1.0 / DomainV();
    double Nu[kMaxNurbsOrder + 1], dNu[kMaxNurbsOrder + 1], Nv[kMaxNurbsOrder + 1], dNv[kMaxNurbsOrder + 1];
    for (size_t k = 0; k < n; ++k) {
      const double u = KnotOf(d.ub, s[k]), v = KnotOf(d.vb, t[k]);
      const int mu = FindSpan(d.uk.data(), d.nu, d.pu, u);
      const int mv = FindSpan(d.vk.data(), d.nv, d.pv, v);
      BasisFunctions(d.uk.data(), mu, d.pu, u, Nu, dNu);
      BasisFunctions(d.vk.data(), mv, d.pv, v, Nv, dNv);
      Vec4 h(0.0), hu(0.0), hv(0.0);
      for (int b = 0; b <= d.pv; ++b) {
        Vec4 row(0.0), rowU(0.0);
        for (int a = 0; a <= d.pu; ++a) {
          const Vec4& c = d.Control(mu - d.pu + a, mv - d.pv + b);
          row += Nu[a] * c;
          rowU += dNu[a] * c;
        }
        h += Nv[b] * row;
        hu += Nv[b] * rowU;
        hv += dNv[b] * row;
      }
      // Quotient rule: P = h.xyz / h.w, P' = (h'.xyz - P h'.w) / h.w.
      const double w = h.w;
      const Vec3 p = Vec3(h) / w;
      P[k] = cameraFromObject.TransformPoint(p);
      dPdu[k] = cameraFromObject.TransformVector((Vec3(hu) - p * hu.w) / w) * scaleU;
      dPdv[k] = cameraFromObject.TransformVector((Vec3(hv) - p * hv.w) / w) * scaleV;
    }
  }

  void BuildStencils(const double* s, const double* t, size_t n, VertexStencil* out) const override {
    const NurbsData& d = *data_;
    const ParamRange range = KnotRange();
    // A piece inside one span keeps that span on its own edges (its uniform
    // values do not leak from the neighbour).
    auto home = [](const std::vector<double>& t, int count, int p, double lo, double hi) {
      const int m = FindSpan(t.data(), count, p, 0.5 * (lo + hi));
      return lo >= t[m] && hi <= t[m + 1] ? m : -1;
    };
    const int homeU = home(d.uk, d.nu, d.pu, range.u0, range.u1);
    const int homeV = home(d.vk, d.nv, d.pv, range.v0, range.v1);
    const int uVarying = d.uSegments + 1;
    double Nu[kMaxNurbsOrder + 1], Nv[kMaxNurbsOrder + 1];
    for (size_t k = 0; k < n; ++k) {
      VertexStencil& st = out[k];
      const double u = KnotOf(d.ub, s[k]), v = KnotOf(d.vb, t[k]);
      const int mu = homeU >= 0 ? homeU : FindSpan(d.uk.data(), d.nu, d.pu, u);
      const int mv = homeV >= 0 ? homeV : FindSpan(d.vk.data(), d.nv, d.pv, v);
      const int su = mu - d.pu, sv = mv - d.pv;  // segments
      st.s = std::clamp((u - d.uk[mu]) / (d.uk[mu + 1] - d.uk[mu]), 0.0, 1.0);
      st.t = std::clamp((v - d.vk[mv]) / (d.vk[mv + 1] - d.vk[mv]), 0.0, 1.0);
      st.uniformIndex = sv * d.uSegments + su;
      st.varying[0] = sv * uVarying + su;
      st.varying[1] = st.varying[0] + 1;
      st.varying[2] = st.varying[0] + uVarying;
      st.varying[3] = st.varying[2] + 1;
      for (int c = 0; c < 4; ++c) st.faceVarying[c] = st.varying[c];
      st.cubic = false;
      if (!d.vertexStencils) continue;
      // Vertex class: the rational basis, weights N_a N_b w_ab / sum.
      BasisFunctions(d.uk.data(), mu, d.pu, u, Nu, nullptr);
      BasisFunctions(d.vk.data(), mv, d.pv, v, Nv, nullptr);
      double sum = 0.0;
      int count = 0;
      for (int b = 0; b <= d.pv; ++b)
        for (int a = 0; a <= d.pu; ++a) {
          const int i = mu - d.pu + a, j = mv - d.pv + b;
          const double weight = Nu[a] * Nv[b] * d.Control(i, j).w;
          st.vertexItems[count] = j * d.nu + i;
          st.vertexWeights[count] = weight;
          sum += weight;
          ++count;
        }
      if (sum != 0.0)
        for (int c = 0; c < count; ++c) st.vertexWeights[c] /= sum;
      st.vertexCount = count;
    }
  }

  std::unique_ptr<ParametricSurface> WithRange(const ParamRange& range) const override {
    return std::make_unique<NurbsSurface>(shared_, data_, range);
  }

  double SplitPoint(bool alongU) const override {
    const double lo = alongU ? range_.u0 : range_.v0, hi = alongU ? range_.u1 : range_.v1;
    const double mid = 0.5 * (lo + hi);
    // Cut at a knot (an integer) while the piece spans more than one span.
    double boundary = std::floor(mid);
    if (boundary <= lo) boundary = std::ceil(mid);
    return boundary > lo && boundary < hi ? boundary : mid;
  }

  bool AutoSplitAlongU() const override {
    const double uSpan = std::ceil(range_.u1) - std::floor(range_.u0);
    const double vSpan = std::ceil(range_.v1) - std::floor(range_.v0);
    if (uSpan > 1.0 || vSpan > 1.0) return uSpan >= vSpan;
    return LongerInU();
  }

  bool UsesTextureCoordinates() const override { return false; }

  double DegenerateStart(double, bool) const override {
    // One point for the whole degenerate edge (a pole): its normal is shared.
    return 0.0;
  }

 private:
  // The piece's rectangle in knot values.
  ParamRange KnotRange() const {
    return {KnotOf(data_->ub, range_.u0), KnotOf(data_->ub, range_.u1), KnotOf(data_->vb, range_.v0),
            KnotOf(data_->vb, range_.v1)};
  }

  std::shared_ptr<const NurbsData> data_;
  TrimRegion::Cover cover_ = TrimRegion::Cover::Kept;
};

// Reads one direction's arguments (count, order, knots, min, max at
// args[first..first+4]); false with a message.
bool ReadDirection(const rib::Request& r, size_t first, const char* name, int* count, int* degree,
                   std::vector<double>* knots, double* lo, double* hi, std::string* error) {
  const int n = r.I(first), order = r.I(first + 1);
  const std::vector<float>& k = r.args[first + 2].floats;
  if (order < 2 || order > kMaxNurbsOrder) {
    *error = std::string(name) + "order must be 2 to " + std::to_string(kMaxNurbsOrder) + ", got " + std::to_string(order);
    return false;
  }
  if (n < order) {
    *error = "needs at least " + std::string(name) + "order (" + std::to_string(order) + ") points along " + name +
             ", got " + std::to_string(n);
    return false;
  }
  if (k.size() != static_cast<size_t>(n) + static_cast<size_t>(order)) {
    *error = std::string(name) + "knot needs n" + name + " + " + name + "order = " +
             std::to_string(static_cast<size_t>(n) + static_cast<size_t>(order)) + " values, got " +
             std::to_string(k.size());
    return false;
  }
  for (size_t i = 0; i < k.size(); ++i) {
    if (!std::isfinite(k[i])) {
      *error = std::string(name) + "knot holds a non-finite value";
      return false;
    }
    if (i > 0 && k[i] < k[i - 1]) {
      *error = std::string(name) + "knot is decreasing at value " + std::to_string(i + 1);
      return false;
    }
  }
  knots->assign(k.begin(), k.end());
  const int p = order - 1;
  const double first_ = (*knots)[static_cast<size_t>(p)], last = (*knots)[static_cast<size_t>(n)];
  if (!(first_ < last)) {
    *error = std::string(name) + "knot has an empty parameter domain";
    return false;
  }
  const double mn = r.F(first + 3), mx = r.F(first + 4);
  if (!std::isfinite(mn) || !std::isfinite(mx)) {
    *error = std::string(name) + "min and " + name + "max must be finite";
    return false;
  }
  *lo = std::clamp(mn, first_, last);
  *hi = std::clamp(mx, first_, last);
  if (!(*lo < *hi)) {
    *error = std::string(name) + "min " + std::to_string(mn) + " must be below " + name + "max " +
             std::to_string(mx) + " inside the knot domain [" + std::to_string(first_) + ", " +
             std::to_string(last) + "]";
    return false;
  }
  *count = n;
  *degree = p;
  return true;
}

}  // namespace

std::unique_ptr<Primitive> NuPatch::Create(const rib::Request& request, const PrimitiveSetup& setup,
                                           rib::DiagnosticSink& sink) {
  if (request.args.size() < 10) return nullptr;
  auto data = std::make_shared<NurbsData>();
  std::string error;
  if (!ReadDirection(request, 0, "u", &data->nu, &data->pu, &data->uk, &data->domain.u0, &data->domain.u1, &error) ||
      !ReadDirection(request, 5, "v", &data->nv, &data->pv, &data->vk, &data->domain.v0, &data->domain.v1, &error)) {
    sink.Error(request.loc, "NuPatch: " + error);
    return nullptr;
  }
  rib::StorageCounts counts;
  if (!rib::ComputeStorageCounts(request, setup.uStep, setup.vStep, &counts, &error)) {
    sink.Error(request.loc, "NuPatch: " + error);
    return nullptr;
  }
  data->uSegments = data->nu - data->pu;
  data->vSegments = data->nv - data->pv;
  const size_t vertices = static_cast<size_t>(data->nu) * static_cast<size_t>(data->nv);
  const rib::Parameter* position = request.Find("Pw");
  if (!position) position = request.Find("P");
  const size_t per = position && position->name == "Pw" ? 4 : 3;
  if (!position || position->floats.size() != vertices * per) {
    sink.Error(request.loc, "NuPatch: needs " + std::to_string(vertices) + " control points in P or Pw (" +
                                std::to_string(vertices * per) + " values)" +
                                (position ? ", got " + std::to_string(position->floats.size()) : std::string()));
    return nullptr;
  }
  const std::vector<float>& f = position->floats;
  if (!std::all_of(f.begin(), f.end(), [](float x) { return std::isfinite(x); })) {
    sink.Error(request.loc, "NuPatch: control points must be finite");
    return nullptr;
  }
  data->control.resize(vertices);
  for (size_t k = 0; k < vertices; ++k) {
    if (per == 3) {
      data->control[k] = Vec4(f[3 * k], f[3 * k + 1], f[3 * k + 2], 1.0);
    } else {
      if (!(f[4 * k + 3] > 0.0f)) {
        sink.Error(request.loc, "NuPatch: Pw weights must be positive (control point " + std::to_string(k) + ")");
        return nullptr;
      }
      data->control[k] = Vec4(f[4 * k], f[4 * k + 1], f[4 * k + 2], f[4 * k + 3]);
    }
  }
  PrimVarSet vars;
  ReadPrimVars(request, counts, true, &vars, sink);
  data->vertexStencils = (data->pu + 1) * (data->pv + 1) <= kMaxStencilItems;
  if (!data->vertexStencils) {
    // Weighted stencils hold at most kMaxStencilItems items: drop vertex variables.
    auto isVertex = [](const PrimVar& var) { return var.decl.storage == rib::StorageClass::Vertex; };
    bool dropped = std::any_of(vars.vars.begin(), vars.vars.end(), isVertex);
    vars.vars.erase(std::remove_if(vars.vars.begin(), vars.vars.end(), isVertex), vars.vars.end());
    for (int* index : {&vars.st, &vars.s, &vars.t, &vars.Cs, &vars.Os, &vars.N})
      if (*index >= 0 && isVertex(vars.standard[static_cast<size_t>(*index)])) {
        *index = -1;
        dropped = true;
      }
    if (dropped)
      sink.Error(request.loc, "NuPatch: vertex variables need uorder * vorder <= " +
                                  std::to_string(kMaxStencilItems) + "; they are ignored");
  }
  if (setup.trimCurves && !setup.trimCurves->curvesPerLoop.empty()) {
    const ParamRange& d = data->domain;
    const double tolerance = 1e-5 * std::max(d.u1 - d.u0, d.v1 - d.v0);
    data->trim = TrimRegion::Build(*setup.trimCurves, setup.trimKeepsInside, tolerance);
  }
  data->ub = Breakpoints(data->uk, data->domain.u0, data->domain.u1);
  data->vb = Breakpoints(data->vk, data->domain.v0, data->domain.v1);
  auto shared = std::make_shared<SurfaceShared>();
  shared->Init(setup, std::move(vars));
  const ParamRange range{0.0, static_cast<double>(data->ub.size() - 1), 0.0, static_cast<double>(data->vb.size() - 1)};
  return std::make_unique<NurbsSurface>(shared, std::move(data), range);
}

}  // namespace primitives

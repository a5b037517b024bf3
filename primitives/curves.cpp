#include "primitives/curves.h"

#include <algorithm>
#include <cmath>

#include "glm/geometric.hpp"
#include "primitives/basis.h"
#include "primitives/parametric.h"
#include "primitives/primvars.h"

namespace primitives {
namespace {

using reyes::Vec4;
using rib::StorageClass;

// Every curve of one request.
struct CurvesData {
  bool cubic = false;
  bool periodic = false;
  Matrix4 basis;
  int step = 1;
  std::vector<int> vertices;          // per curve
  std::vector<int> segments;          // per curve
  std::vector<size_t> vertexStart;    // per curve: first vertex item
  std::vector<size_t> varyingStart;   // per curve: first varying item
  std::vector<Vec3> control;          // object space
  Widths widths;
  double lengthScale = 1.0;           // object -> camera lengths
  std::vector<Bound3> bounds;         // per curve, camera space, widened
  bool orthographic = false;

  int VaryingCount(int c) const { return periodic ? segments[c] : segments[c] + 1; }
  // Vertex item of control point a (0..3, or 0..1 when linear) of segment s of curve c.
  size_t VertexItem(int c, int s, int a) const {
    return vertexStart[c] + static_cast<size_t>((s * (cubic ? step : 1) + a) % vertices[c]);
  }
  // Varying item of end e (0, 1) of segment s of curve c.
  size_t VaryingItem(int c, int s, int e) const {
    return varyingStart[c] + static_cast<size_t>((s + e) % VaryingCount(c));
  }
  // Camera-space width at local t of segment s of curve c.
  double Width(int c, int s, double t) const {
    const Widths& w = widths;
    double value = w.constant;
    if (!w.values.empty()) {
      switch (w.storage) {
        case StorageClass::Constant: value = w.values[0]; break;
        case StorageClass::Uniform: value = w.values[static_cast<size_t>(c)]; break;
        case StorageClass::Vertex:
          if (!cubic) {
            value = (1.0 - t) * w.values[VertexItem(c, s, 0)] + t * w.values[VertexItem(c, s, 1)];
          } else {
            double wt[4], dw[4];
            BasisWeights(basis, t, wt, dw);
            value = 0.0;
            for (int a = 0; a < 4; ++a) value += wt[a] * w.values[VertexItem(c, s, a)];
          }
          break;
        default: value = (1.0 - t) * w.values[VaryingItem(c, s, 0)] + t * w.values[VaryingItem(c, s, 1)];
      }
    }
    return std::max(0.0, value) * lengthScale;
  }
  // The largest camera-space width on segments [s0, s1] of curve c (an upper bound).
  double MaxWidth(int c, int s0, int s1) const {
    const Widths& w = widths;
    double most = w.constant;
    if (!w.values.empty()) {
      most = 0.0;
      for (int s = s0; s <= s1; ++s) {
        switch (w.storage) {
          case StorageClass::Constant: most = std::max(most, double(w.values[0])); break;
          case StorageClass::Uniform: most = std::max(most, double(w.values[static_cast<size_t>(c)])); break;
          case StorageClass::Vertex: {
            // A cubic blend may overshoot its control values: bound by the sum of |weights| (<= 2 for the
            // standard bases) times the largest.
            double m = 0.0;
            for (int a = 0; a < (cubic ? 4 : 2); ++a) m = std::max(m, double(w.values[VertexItem(c, s, a)]));
            most = std::max(most, cubic ? 2.0 * m : m);
            break;
          }
          default:
            most = std::max({most, double(w.values[VaryingItem(c, s, 0)]), double(w.values[VaryingItem(c, s, 1)])});
        }
      }
    }
    return most * lengthScale;
  }
};

// Segment and local parameter of curve parameter v in [0, segments].
void Locate(double v, int segments, int* segment, double* local) {
  int s = static_cast<int>(std::floor(v));
  s = std::clamp(s, 0, segments - 1);
  *segment = s;
  *local = v - s;
}

// A unit vector perpendicular to d (any, stable).
Vec3 Perpendicular(const Vec3& d) {
  Vec3 axis = std::fabs(d.x) < 0.9 * glm::length(d) ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  Vec3 p = glm::cross(d, axis);
  double len = glm::length(p);
  return len > 0.0 ? p / len : Vec3(1, 0, 0);
}

// The camera-space bound of curve c over [v0, v1] without its width.
Bound3 CentreBound(const CurvesData& d, const Matrix4& cameraFromObject, int c, double v0, double v1) {
  Bound3 bound;
  const int segs = d.segments[c];
  const int first = std::clamp(static_cast<int>(std::floor(v0)), 0, segs - 1);
  const int last = std::clamp(static_cast<int>(std::floor(v1)), first, segs - 1);
  for (int s = first; s <= last; ++s) {
    const double a = std::max(v0 - s, 0.0), b = std::min(v1 - s, 1.0);
    if (!d.cubic) {
      const Vec3 p0 = d.control[d.VertexItem(c, s, 0)], p1 = d.control[d.VertexItem(c, s, 1)];
      bound.Extend(cameraFromObject.TransformPoint((1.0 - a) * p0 + a * p1));
      bound.Extend(cameraFromObject.TransformPoint((1.0 - b) * p0 + b * p1));
      continue;
    }
    Vec4 cv[4], hull[4];
    for (int k = 0; k < 4; ++k) cv[k] = Vec4(d.control[d.VertexItem(c, s, k)], 1.0);
    BezierOf(d.basis, cv, a, b, hull);
    for (const Vec4& h : hull) bound.Extend(cameraFromObject.TransformPoint(Vec3(h)));
  }
  return bound;
}

Bound3 Widened(const Bound3& b, double halfWidth) {
  if (b.IsEmpty()) return b;
  return Padded(Bound3(b.min - Vec3(halfWidth), b.max + Vec3(halfWidth)));
}

// One curve, or a piece of it along v.
class CurvePiece final : public ParametricSurface {
 public:
  CurvePiece(std::shared_ptr<const SurfaceShared> shared, std::shared_ptr<const CurvesData> data, int curve,
             const ParamRange& range)
      : ParametricSurface(std::move(shared), range), data_(std::move(data)), curve_(curve) {}

  Bound3 Bound() const override {
    const CurvesData& d = *data_;
    if (range_.v0 == 0.0 && range_.v1 == d.segments[curve_]) return d.bounds[static_cast<size_t>(curve_)];
    const int segs = d.segments[curve_];
    const int first = std::clamp(static_cast<int>(std::floor(range_.v0)), 0, segs - 1);
    const int last = std::clamp(static_cast<int>(std::floor(range_.v1)), first, segs - 1);
    return Widened(CentreBound(d, shared_->setup.cameraFromObject, curve_, range_.v0, range_.v1),
                   0.5 * d.MaxWidth(curve_, first, last));
  }

  void Split(SplitDirection, std::vector<std::unique_ptr<Primitive>>& out) const override {
    ParametricSurface::Split(SplitDirection::V, out);
  }

  int FixedRateU() const override { return 1; }

 protected:
  double DomainV() const override { return data_->segments[curve_]; }
  bool UsesTextureCoordinates() const override { return false; }

  void EvaluateGeometry(const double* u, const double* v, size_t n, Vec3* P, Vec3* dPdu,
                        Vec3* dPdv) const override {
    const CurvesData& d = *data_;
    const SurfaceShared& shared = *shared_;
    const Matrix4& m = shared.setup.cameraFromObject;
    const int c = curve_, segs = d.segments[c];
    // The oriented ribbon's normals, in camera space, when "N" is given.
    std::vector<float> normals;
    if (const PrimVar* nvar = shared.vars.Standard(shared.vars.N)) {
      std::vector<VertexStencil> stencils(n);
      BuildStencils(u, v, n, stencils.data());
      bool uniform = false;
      InterpolatePrimVar(*nvar, stencils.data(), n, &normals, &uniform);
      if (uniform) {
        std::vector<float> planes(3 * n);
        for (int k = 0; k < 3; ++k) std::fill(planes.begin() + k * n, planes.begin() + (k + 1) * n, normals[k]);
        normals = std::move(planes);
      }
    }
    for (size_t k = 0; k < n; ++k) {
      int s;
      double t;
      Locate(v[k], segs, &s, &t);
      Vec3 p(0.0), dp(0.0);
      if (d.cubic) {
        double w[4], dw[4];
        BasisWeights(d.basis, t, w, dw);
        for (int a = 0; a < 4; ++a) {
          const Vec3& cv = d.control[d.VertexItem(c, s, a)];
          p += w[a] * cv;
          dp += dw[a] * cv;
        }
      } else {
        const Vec3 &p0 = d.control[d.VertexItem(c, s, 0)], &p1 = d.control[d.VertexItem(c, s, 1)];
        p = (1.0 - t) * p0 + t * p1;
        dp = p1 - p0;
      }
      const Vec3 centre = m.TransformPoint(p), tangent = m.TransformVector(dp);
      Vec3 across;
      if (!normals.empty()) {
        const Vec3 nobj(normals[k], normals[n + k], normals[2 * n + k]);
        across = glm::cross(tangent, shared.normalMatrix.TransformVector(nobj));
      } else {
        const Vec3 view = d.orthographic ? Vec3(0, 0, 1) : centre;
        across = glm::cross(view, tangent);
      }
      const double len = glm::length(across);
      if (len > 0.0 && std::isfinite(len)) across /= len;
      else across = Perpendicular(glm::length(tangent) > 0.0 ? tangent : Vec3(0, 0, 1));
      const double width = d.Width(c, s, t);
      P[k] = centre + (u[k] - 0.5) * width * across;
      dPdu[k] = width * across;
      dPdv[k] = tangent;
    }
  }

  void BuildStencils(const double* u, const double* v, size_t n, VertexStencil* out) const override {
    const CurvesData& d = *data_;
    const int c = curve_;
    for (size_t k = 0; k < n; ++k) {
      VertexStencil& st = out[k];
      int s;
      double t;
      Locate(v[k], d.segments[c], &s, &t);
      st.uniformIndex = c;
      const int a = static_cast<int>(d.VaryingItem(c, s, 0)), b = static_cast<int>(d.VaryingItem(c, s, 1));
      st.varying[0] = st.varying[1] = st.faceVarying[0] = st.faceVarying[1] = a;
      st.varying[2] = st.varying[3] = st.faceVarying[2] = st.faceVarying[3] = b;
      st.s = u[k];
      st.t = t;
      if (d.cubic) {
        double w[4], dw[4];
        BasisWeights(d.basis, t, w, dw);
        st.vertexCount = 4;
        for (int i = 0; i < 4; ++i) {
          st.vertexItems[i] = static_cast<int>(d.VertexItem(c, s, i));
          st.vertexWeights[i] = w[i];
        }
      } else {
        st.vertexCount = 2;
        st.vertexItems[0] = static_cast<int>(d.VertexItem(c, s, 0));
        st.vertexItems[1] = static_cast<int>(d.VertexItem(c, s, 1));
        st.vertexWeights[0] = 1.0 - t;
        st.vertexWeights[1] = t;
      }
    }
  }

  std::unique_ptr<ParametricSurface> WithRange(const ParamRange& range) const override {
    return std::make_unique<CurvePiece>(shared_, data_, curve_, range);
  }

  double SplitPoint(bool alongU) const override {
    if (alongU) return ParametricSurface::SplitPoint(true);
    const double lo = range_.v0, hi = range_.v1, mid = 0.5 * (lo + hi);
    // At a segment boundary while the piece spans more than one segment.
    double boundary = std::floor(mid);
    if (boundary <= lo) boundary = std::ceil(mid);
    return boundary > lo && boundary < hi ? boundary : mid;
  }

 private:
  std::shared_ptr<const CurvesData> data_;
  int curve_;
};

// The curves [first, last) of a request.
class CurveRange final : public PartRange {
 public:
  CurveRange(std::shared_ptr<const SurfaceShared> shared, std::shared_ptr<const CurvesData> data, size_t first,
             size_t last)
      : PartRange(first, last), shared_(std::move(shared)), data_(std::move(data)) {}

  Bound3 Bound() const override {
    Bound3 b;
    for (size_t i = first_; i < last_; ++i) b.Extend(data_->bounds[i]);
    return b;
  }
  bool PartsShareDensity() const override { return false; }

 protected:
  std::unique_ptr<Primitive> WithParts(size_t first, size_t last) const override {
    return std::make_unique<CurveRange>(shared_, data_, first, last);
  }
  void AppendPart(size_t i, std::vector<std::unique_ptr<Primitive>>& out) const override {
    const int c = static_cast<int>(i);
    out.push_back(std::make_unique<CurvePiece>(shared_, data_, c, ParamRange{0.0, 1.0, 0.0, double(data_->segments[i])}));
  }

 private:
  std::shared_ptr<const SurfaceShared> shared_;
  std::shared_ptr<const CurvesData> data_;
};

}  // namespace

std::unique_ptr<Primitive> Curves::Create(const rib::Request& request, const PrimitiveSetup& setup,
                                          rib::DiagnosticSink& sink) {
  if (request.args.size() < 3 || request.args[0].strings.empty() || request.args[2].strings.empty()) {
    sink.Error(request.loc, "Curves: needs type, nvertices and wrap");
    return nullptr;
  }
  rib::StorageCounts counts;
  const rib::Parameter* position = CountedPositions(request, setup, "Curves", &counts, sink);
  if (!position) return nullptr;
  auto data = std::make_shared<CurvesData>();
  data->cubic = request.S(0) == "cubic";
  data->periodic = request.S(2) == "periodic";
  data->basis = setup.vBasis;
  data->step = std::max(setup.vStep, 1);
  data->orthographic = setup.orthographic;
  data->lengthScale = LengthScale(setup.cameraFromObject);
  const std::vector<int>& nverts = request.args[1].ints;
  size_t vertexStart = 0, varyingStart = 0;
  for (int nv : nverts) {
    // ComputeStorageCounts has checked nv against the basis.
    int segs = !data->cubic ? (data->periodic ? nv : nv - 1)
                            : (data->periodic ? nv / data->step : (nv - 4) / data->step + 1);
    data->vertices.push_back(nv);
    data->segments.push_back(segs);
    data->vertexStart.push_back(vertexStart);
    data->varyingStart.push_back(varyingStart);
    vertexStart += static_cast<size_t>(nv);
    varyingStart += static_cast<size_t>(data->periodic ? segs : segs + 1);
  }
  if (nverts.empty()) return nullptr;
  const std::vector<float>& f = position->floats;
  data->control.resize(f.size() / 3);
  for (size_t k = 0; k < data->control.size(); ++k) data->control[k] = Vec3(f[3 * k], f[3 * k + 1], f[3 * k + 2]);
  PrimVarSet vars;
  ReadPrimVars(request, counts, true, &vars, sink);
  if (!TakeWidths(request, &vars, &data->widths, sink)) return nullptr;
  for (size_t c = 0; c < nverts.size(); ++c) {
    const int segs = data->segments[c];
    data->bounds.push_back(Widened(CentreBound(*data, setup.cameraFromObject, static_cast<int>(c), 0.0, segs),
                                   0.5 * data->MaxWidth(static_cast<int>(c), 0, segs - 1)));
  }
  PrimitiveSetup curveSetup = setup;
  curveSetup.flipNormals = false;  // Ng faces the eye (or lies along N): see curves.h
  auto shared = std::make_shared<SurfaceShared>();
  shared->Init(curveSetup, std::move(vars));
  std::shared_ptr<const CurvesData> frozen = std::move(data);
  if (nverts.size() == 1)
    return std::make_unique<CurvePiece>(shared, frozen, 0, ParamRange{0.0, 1.0, 0.0, double(frozen->segments[0])});
  return std::make_unique<CurveRange>(shared, frozen, 0, nverts.size());
}

}  // namespace primitives

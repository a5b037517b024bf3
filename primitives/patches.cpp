#include "primitives/patches.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "primitives/basis.h"
#include "primitives/parametric.h"

namespace primitives {
namespace {

using reyes::Vec4;

// The control net and layout of one mesh.
struct MeshData {
  bool cubic = false;
  bool rational = false;          // positions from Pw: blend w too
  int nu = 0, nv = 0;             // vertices
  bool uPeriodic = false, vPeriodic = false;
  int uPatches = 0, vPatches = 0;
  int uVarying = 0, vVarying = 0;  // varying items per direction
  Matrix4 uBasis, vBasis;
  int uStep = 3, vStep = 3;
  std::vector<Vec4> control;  // object space, homogeneous, u fastest

  // Vertex index of control point a (0..3) of patch p along u.
  int UIndex(int p, int a) const { return (p * (cubic ? uStep : 1) + a) % nu; }
  int VIndex(int p, int b) const { return (p * (cubic ? vStep : 1) + b) % nv; }
};

// Patch index and local parameter of a mesh parameter in [0, patches].
void Locate(double x, int patches, bool periodic, int* patch, double* local) {
  if (periodic && x >= patches) x -= patches;
  int p = static_cast<int>(std::floor(x));
  p = std::clamp(p, 0, patches - 1);
  *patch = p;
  *local = x - p;
}

// Like Locate, but a piece inside one patch keeps that patch on its own
// edges, so its uniform and facevarying values do not leak from the
// neighbour (P still uses Locate, which neighbours share).
void LocateForVariables(double x, double lo, double hi, int patches, bool periodic, int* patch,
                        double* local) {
  int home = static_cast<int>(std::floor(lo));
  if (home >= 0 && home < patches && hi <= home + 1.0) {
    *patch = home;
    *local = std::clamp(x - home, 0.0, 1.0);
    return;
  }
  Locate(x, patches, periodic, patch, local);
}

Vec3 Project(const Vec4& h) { return h.w != 0.0 ? Vec3(h) / h.w : Vec3(h); }

class MeshSurface final : public ParametricSurface {
 public:
  MeshSurface(std::shared_ptr<const SurfaceShared> shared, std::shared_ptr<const MeshData> mesh,
              const ParamRange& range)
      : ParametricSurface(std::move(shared), range), mesh_(std::move(mesh)) {}

  Bound3 Bound() const override {
    const MeshData& m = *mesh_;
    const Matrix4& cameraFromObject = shared_->setup.cameraFromObject;
    Bound3 bound;
    // The patches a range touches, with the local interval on each. A piece
    // ending on a patch boundary evaluates that edge with the next patch
    // (the first one when periodic), see the file comment, and bases such as
    // power need not join continuously there: bound that edge too.
    struct Span {
      int patch;
      double lo, hi;
    };
    auto spans = [](double x0, double x1, int patches, bool periodic) {
      std::vector<Span> out;
      int first = std::clamp(static_cast<int>(std::floor(x0)), 0, patches - 1);
      int last = std::clamp(static_cast<int>(std::floor(x1)), first, patches - 1);
      for (int p = first; p <= last; ++p)
        out.push_back({p, std::max(x0 - p, 0.0), std::min(x1 - p, 1.0)});
      if (periodic && x1 >= patches) out.push_back({0, 0.0, 0.0});
      return out;
    };
    std::vector<Span> uSpans = spans(range_.u0, range_.u1, m.uPatches, m.uPeriodic);
    std::vector<Span> vSpans = spans(range_.v0, range_.v1, m.vPatches, m.vPeriodic);
    for (const Span& vs : vSpans)
      for (const Span& us : uSpans) {
        int pi = us.patch, pj = vs.patch;
        double a = us.lo, b = us.hi, c = vs.lo, d = vs.hi;
        if (!m.cubic) {
          double corners[4][2] = {{a, c}, {b, c}, {a, d}, {b, d}};
          for (auto& corner : corners)
            bound.Extend(cameraFromObject.TransformPoint(Project(Bilinear(pi, pj, corner[0], corner[1]))));
          continue;
        }
        // Bezier hull of the sub-patch: rows in u, then columns in v.
        Vec4 rows[4][4];
        for (int bb = 0; bb < 4; ++bb) {
          Vec4 c4[4];
          for (int aa = 0; aa < 4; ++aa) c4[aa] = Control(pi, pj, aa, bb);
          BezierOf(m.uBasis, c4, a, b, rows[bb]);
        }
        for (int aa = 0; aa < 4; ++aa) {
          Vec4 column[4] = {rows[0][aa], rows[1][aa], rows[2][aa], rows[3][aa]}, hull[4];
          BezierOf(m.vBasis, column, c, d, hull);
          for (Vec4 h : hull) {
            if (!m.rational) h.w = 1.0;  // bases need not sum to one (hermite, power)
            bound.Extend(cameraFromObject.TransformPoint(Project(h)));
          }
        }
      }
    double extent = std::max({std::abs(bound.min.x), std::abs(bound.min.y), std::abs(bound.min.z),
                              std::abs(bound.max.x), std::abs(bound.max.y), std::abs(bound.max.z)});
    Vec3 pad(1e-6 * extent + 1e-30);
    return Bound3(bound.min - pad, bound.max + pad);
  }

 protected:
  double DomainU() const override { return mesh_->uPatches; }
  double DomainV() const override { return mesh_->vPatches; }

  void EvaluateGeometry(const double* u, const double* v, size_t n, Vec3* P, Vec3* dPdu,
                        Vec3* dPdv) const override {
    const MeshData& m = *mesh_;
    const Matrix4& cameraFromObject = shared_->setup.cameraFromObject;
    // A grid's vertices come row by row: every row has the same u (each
    // column's patch and basis weights are found once, in the first row),
    // and each row one v (its weights found once per row).
    const size_t row = RowLength(v, n);
    // A cubic column also keeps, for the row of patches last used, its
    // control points blended along u (the inner sums below, which depend
    // on the column and that row of patches only, not on v).
    struct Along {
      int patch = 0;
      double local = 0.0, w[4] = {}, dw[4] = {};
      int blendedRow = -1;  ///< the patch row of blended and blendedU
      Vec4 blended[4], blendedU[4];
    };
    thread_local std::vector<Along> columns;
    thread_local std::vector<size_t> columnOf;  // the entry of columns vertex k uses
    columns.resize(n);
    columnOf.resize(n);
    Along across;
    bool acrossSet = false;
    double acrossV = 0.0;
    for (size_t k = 0; k < n; ++k) {
      if (k >= row && u[k] == u[k - row]) {
        columnOf[k] = columnOf[k - row];
      } else {
        columnOf[k] = k;
        Along& fresh = columns[k];
        Locate(u[k], m.uPatches, m.uPeriodic, &fresh.patch, &fresh.local);
        if (m.cubic) BasisWeights(m.uBasis, fresh.local, fresh.w, fresh.dw);
        fresh.blendedRow = -1;
      }
      Along& col = columns[columnOf[k]];
      if (!acrossSet || !(v[k] == acrossV)) {
        Locate(v[k], m.vPatches, m.vPeriodic, &across.patch, &across.local);
        if (m.cubic) BasisWeights(m.vBasis, across.local, across.w, across.dw);
        acrossSet = true;
        acrossV = v[k];
      }
      const int pi = col.patch, pj = across.patch;
      const double s = col.local, t = across.local;
      Vec4 h, hu, hv;
      if (m.cubic) {
        const double *wu = col.w, *dwu = col.dw, *wv = across.w, *dwv = across.dw;
        if (col.blendedRow != pj) {
          for (int b = 0; b < 4; ++b) {
            Vec4 blend(0.0), blendU(0.0);
            for (int a = 0; a < 4; ++a) {
              const Vec4& c = Control(pi, pj, a, b);
              blend += wu[a] * c;
              blendU += dwu[a] * c;
            }
            col.blended[b] = blend;
            col.blendedU[b] = blendU;
          }
          col.blendedRow = pj;
        }
        h = hu = hv = Vec4(0.0);
        for (int b = 0; b < 4; ++b) {
          h += wv[b] * col.blended[b];
          hu += wv[b] * col.blendedU[b];
          hv += dwv[b] * col.blended[b];
        }
      } else {
        const Vec4 &c00 = Control(pi, pj, 0, 0), &c10 = Control(pi, pj, 1, 0);
        const Vec4 &c01 = Control(pi, pj, 0, 1), &c11 = Control(pi, pj, 1, 1);
        h = Bilinear(pi, pj, s, t);
        hu = (1.0 - t) * (c10 - c00) + t * (c11 - c01);
        hv = (1.0 - s) * (c01 - c00) + s * (c11 - c10);
      }
      // Quotient rule for rational (Pw) patches. Without Pw the weights of
      // hermite and power bases do not sum to one, so w is not blended.
      if (!m.rational) {
        h.w = 1.0;
        hu.w = hv.w = 0.0;
      }
      double w = h.w != 0.0 ? h.w : 1.0;
      Vec3 p = Vec3(h) / w;
      Vec3 du = (Vec3(hu) - p * hu.w) / w, dv = (Vec3(hv) - p * hv.w) / w;
      P[k] = cameraFromObject.TransformPoint(p);
      dPdu[k] = cameraFromObject.TransformVector(du);
      dPdv[k] = cameraFromObject.TransformVector(dv);
    }
  }

  void BuildStencils(const double* u, const double* v, size_t n, VertexStencil* out) const override {
    const MeshData& m = *mesh_;
    for (size_t k = 0; k < n; ++k) {
      VertexStencil& st = out[k];
      int pi, pj;
      LocateForVariables(u[k], range_.u0, range_.u1, m.uPatches, m.uPeriodic, &pi, &st.s);
      LocateForVariables(v[k], range_.v0, range_.v1, m.vPatches, m.vPeriodic, &pj, &st.t);
      int patch = pj * m.uPatches + pi;
      st.uniformIndex = patch;
      int ua = pi, ub = (pi + 1) % m.uVarying, va = pj, vb = (pj + 1) % m.vVarying;
      st.varying[0] = va * m.uVarying + ua;
      st.varying[1] = va * m.uVarying + ub;
      st.varying[2] = vb * m.uVarying + ua;
      st.varying[3] = vb * m.uVarying + ub;
      for (int c = 0; c < 4; ++c) st.faceVarying[c] = 4 * patch + c;
      st.cubic = m.cubic;
      if (m.cubic) {
        double dw[4];
        BasisWeights(m.uBasis, st.s, st.wu, dw);
        BasisWeights(m.vBasis, st.t, st.wv, dw);
        for (int b = 0; b < 4; ++b)
          for (int a = 0; a < 4; ++a) st.vertex[b * 4 + a] = m.VIndex(pj, b) * m.nu + m.UIndex(pi, a);
      }
    }
  }

  std::unique_ptr<ParametricSurface> WithRange(const ParamRange& range) const override {
    return std::make_unique<MeshSurface>(shared_, mesh_, range);
  }

  double SplitPoint(bool alongU) const override {
    double lo = alongU ? range_.u0 : range_.v0, hi = alongU ? range_.u1 : range_.v1;
    double mid = 0.5 * (lo + hi);
    // Cut at a patch boundary while the piece spans more than one patch.
    double boundary = std::floor(mid);
    if (boundary <= lo) boundary = std::ceil(mid);
    return boundary > lo && boundary < hi ? boundary : mid;
  }

  bool AutoSplitAlongU() const override {
    double uSpan = std::ceil(range_.u1) - std::floor(range_.u0);
    double vSpan = std::ceil(range_.v1) - std::floor(range_.v0);
    if (uSpan > 1.0 || vSpan > 1.0) return uSpan >= vSpan;
    return LongerInU();
  }

 private:
  const Vec4& Control(int pi, int pj, int a, int b) const {
    const MeshData& m = *mesh_;
    return m.control[static_cast<size_t>(m.VIndex(pj, b)) * m.nu + m.UIndex(pi, a)];
  }
  Vec4 Bilinear(int pi, int pj, double s, double t) const {
    const Vec4 &c00 = Control(pi, pj, 0, 0), &c10 = Control(pi, pj, 1, 0);
    const Vec4 &c01 = Control(pi, pj, 0, 1), &c11 = Control(pi, pj, 1, 1);
    Vec4 bottom = (1.0 - s) * c00 + s * c10, top = (1.0 - s) * c01 + s * c11;
    return (1.0 - t) * bottom + t * top;
  }

  std::shared_ptr<const MeshData> mesh_;
};

bool ParseWrap(const std::string& text, bool* periodic) {
  if (text == "periodic") *periodic = true;
  else if (text == "nonperiodic") *periodic = false;
  else return false;
  return true;
}

std::unique_ptr<Primitive> MakeMesh(const rib::Request& request, const PrimitiveSetup& setup,
                                    rib::DiagnosticSink& sink, MeshData mesh) {
  std::string name(rib::RequestName(request.id));
  rib::StorageCounts counts;
  std::string error;
  if (!rib::ComputeStorageCounts(request, setup.uStep, setup.vStep, &counts, &error)) {
    sink.Error(request.loc, name + ": " + error);
    return nullptr;
  }
  if (mesh.cubic) {
    if (mesh.uPeriodic) mesh.uPatches = mesh.nu / mesh.uStep;
    else mesh.uPatches = (mesh.nu - 4) / mesh.uStep + 1;
    if (mesh.vPeriodic) mesh.vPatches = mesh.nv / mesh.vStep;
    else mesh.vPatches = (mesh.nv - 4) / mesh.vStep + 1;
  } else {
    mesh.uPatches = mesh.uPeriodic ? mesh.nu : mesh.nu - 1;
    mesh.vPatches = mesh.vPeriodic ? mesh.nv : mesh.nv - 1;
  }
  mesh.uVarying = mesh.uPeriodic ? mesh.uPatches : mesh.uPatches + 1;
  mesh.vVarying = mesh.vPeriodic ? mesh.vPatches : mesh.vPatches + 1;
  if (mesh.uPatches < 1 || mesh.vPatches < 1) {
    sink.Error(request.loc, name + ": no complete patch");
    return nullptr;
  }
  size_t vertices = static_cast<size_t>(mesh.nu) * mesh.nv;
  const rib::Parameter* position = nullptr;
  for (const char* key : {"P", "Pw", "Pz"})
    if (!position) position = request.Find(key);
  int per = position ? (position->name == "P" ? 3 : position->name == "Pw" ? 4 : 1) : 0;
  if (!position || position->floats.size() != vertices * per) {
    sink.Error(request.loc, name + ": needs " + std::to_string(vertices) +
                                " positions in P, Pw or Pz");
    return nullptr;
  }
  const std::vector<float>& f = position->floats;
  mesh.rational = per == 4;
  mesh.control.resize(vertices);
  for (size_t k = 0; k < vertices; ++k) {
    if (per == 3) {
      mesh.control[k] = Vec4(f[3 * k], f[3 * k + 1], f[3 * k + 2], 1.0);
    } else if (per == 4) {
      mesh.control[k] = Vec4(f[4 * k], f[4 * k + 1], f[4 * k + 2], f[4 * k + 3]);
    } else {
      int i = static_cast<int>(k % mesh.nu), j = static_cast<int>(k / mesh.nu);
      double x = mesh.uPeriodic ? double(i) / mesh.nu : double(i) / std::max(mesh.nu - 1, 1);
      double y = mesh.vPeriodic ? double(j) / mesh.nv : double(j) / std::max(mesh.nv - 1, 1);
      mesh.control[k] = Vec4(x, y, f[k], 1.0);
    }
  }
  PrimVarSet vars;
  ReadPrimVars(request, counts, true, &vars, sink);
  auto shared = std::make_shared<SurfaceShared>();
  shared->Init(setup, std::move(vars));
  ParamRange range{0.0, double(mesh.uPatches), 0.0, double(mesh.vPatches)};
  auto data = std::make_shared<const MeshData>(std::move(mesh));
  return std::make_unique<MeshSurface>(shared, data, range);
}

bool ParseType(const rib::Request& request, rib::DiagnosticSink& sink, bool* cubic) {
  const std::string& type = request.S(0);
  if (type == "bicubic") *cubic = true;
  else if (type == "bilinear") *cubic = false;
  else {
    sink.Error(request.loc, std::string(rib::RequestName(request.id)) + ": unknown type '" + type + "'");
    return false;
  }
  return true;
}

}  // namespace

std::unique_ptr<Primitive> Patch::Create(const rib::Request& request, const PrimitiveSetup& setup,
                                         rib::DiagnosticSink& sink) {
  MeshData mesh;
  if (request.args.empty() || request.args[0].strings.empty() || !ParseType(request, sink, &mesh.cubic))
    return nullptr;
  mesh.nu = mesh.nv = mesh.cubic ? 4 : 2;
  mesh.uBasis = setup.uBasis;
  mesh.vBasis = setup.vBasis;
  mesh.uStep = std::max(setup.uStep, 1);
  mesh.vStep = std::max(setup.vStep, 1);
  return MakeMesh(request, setup, sink, std::move(mesh));
}

std::unique_ptr<Primitive> PatchMesh::Create(const rib::Request& request,
                                             const PrimitiveSetup& setup,
                                             rib::DiagnosticSink& sink) {
  MeshData mesh;
  if (request.args.size() < 5 || request.args[0].strings.empty() ||
      !ParseType(request, sink, &mesh.cubic))
    return nullptr;
  mesh.nu = request.I(1);
  mesh.nv = request.I(3);
  if (request.args[2].strings.empty() || request.args[4].strings.empty() ||
      !ParseWrap(request.S(2), &mesh.uPeriodic) || !ParseWrap(request.S(4), &mesh.vPeriodic)) {
    sink.Error(request.loc, "PatchMesh: wrap mode must be \"periodic\" or \"nonperiodic\"");
    return nullptr;
  }
  mesh.uBasis = setup.uBasis;
  mesh.vBasis = setup.vBasis;
  mesh.uStep = std::max(setup.uStep, 1);
  mesh.vStep = std::max(setup.vStep, 1);
  return MakeMesh(request, setup, sink, std::move(mesh));
}

}  // namespace primitives

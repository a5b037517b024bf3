#include "primitives/subdivision.h"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/ptexIndices.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>

#include "primitives/parametric.h"

namespace primitives {
namespace {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

// How deep adaptive refinement isolates irregular features; Gregory end
// caps approximate the limit inside the last level's ring around them.
// Sharp ones (semi-sharp creases, crease ends, corners) go as deep as
// OpenSubdiv allows, smooth extraordinary vertices less deep: the patch
// table's size grows with the level there, about 3 patches per level for
// each face around one (a triangulated mesh under Catmull-Clark, every
// vertex extraordinary: 6 KB per face at 2, 11 KB at 3, 20 KB at 4, 80 KB at
// 10), and the surface there moves by about 0.2% of a face's size from 3 to
// 10 (0.5% at 2, 0.08% at 4; its normal by 0.26 degrees at 3).
constexpr int kSharpIsolationLevel = 10;
constexpr int kSmoothIsolationLevel = 3;

// ---------------------------------------------------------------------------
// OpenSubdiv reports topology errors through one global callback: collect
// them for the mesh being set up on this thread.

thread_local std::string* osdMessages = nullptr;

void OnOsdError(Far::ErrorType, const char* message) {
  if (!osdMessages) return;
  if (!osdMessages->empty()) *osdMessages += "; ";
  *osdMessages += message;
}
void OnOsdWarning(const char*) {}

void InstallOsdCallbacks() {
  static std::once_flag once;
  std::call_once(once, [] {
    Far::SetErrorCallback(&OnOsdError);
    Far::SetWarningCallback(&OnOsdWarning);
  });
}

// ---------------------------------------------------------------------------
// Flat arrays of `stride` doubles per item, as OpenSubdiv's refiners and
// stencil tables read and write them.

struct Row {
  double* p;
  int n;
  void Clear(void* = nullptr) {
    for (int i = 0; i < n; ++i) p[i] = 0.0;
  }
  void AddWithWeight(const Row& src, double w) {
    for (int i = 0; i < n; ++i) p[i] += w * src.p[i];
  }
};

struct Rows {
  double* data;
  int stride;
  Row operator[](int i) const { return Row{data + static_cast<size_t>(i) * stride, stride}; }
};

// Refines base values (nBase items of `stride`) to every level and the
// patch table's local points: the control points the patches index.
std::vector<double> RefineVertex(const Far::TopologyRefiner& refiner, const Far::PatchTable& table,
                                 const double* base, int stride) {
  const int total = refiner.GetNumVerticesTotal(), local = table.GetNumLocalPoints();
  std::vector<double> all(static_cast<size_t>(total + local) * stride, 0.0);
  const int nBase = refiner.GetLevel(0).GetNumVertices();
  std::copy(base, base + static_cast<size_t>(nBase) * stride, all.begin());
  Far::PrimvarRefinerReal<double> primvars(refiner);
  size_t offset = 0;
  for (int level = 1; level <= refiner.GetMaxLevel(); ++level) {
    size_t next =
        offset + static_cast<size_t>(refiner.GetLevel(level - 1).GetNumVertices()) * stride;
    Rows src{all.data() + offset, stride}, dst{all.data() + next, stride};
    primvars.Interpolate(level, src, dst);
    offset = next;
  }
  if (local > 0)
    if (const auto* stencils = table.GetLocalPointStencilTable<double>()) {
      Rows src{all.data(), stride}, dst{all.data() + static_cast<size_t>(total) * stride, stride};
      stencils->UpdateValues(src, dst);
    }
  return all;
}

// The same for the values of facevarying channel 0.
std::vector<double> RefineFaceVarying(const Far::TopologyRefiner& refiner,
                                      const Far::PatchTable& table, const double* base,
                                      int stride) {
  const int total = refiner.GetNumFVarValuesTotal(0), local = table.GetNumLocalPointsFaceVarying(0);
  std::vector<double> all(static_cast<size_t>(total + local) * stride, 0.0);
  const int nBase = refiner.GetLevel(0).GetNumFVarValues(0);
  std::copy(base, base + static_cast<size_t>(nBase) * stride, all.begin());
  Far::PrimvarRefinerReal<double> primvars(refiner);
  size_t offset = 0;
  for (int level = 1; level <= refiner.GetMaxLevel(); ++level) {
    size_t next =
        offset + static_cast<size_t>(refiner.GetLevel(level - 1).GetNumFVarValues(0)) * stride;
    Rows src{all.data() + offset, stride}, dst{all.data() + next, stride};
    primvars.InterpolateFaceVarying(level, src, dst, 0);
    offset = next;
  }
  if (local > 0)
    if (const auto* stencils = table.GetLocalPointFaceVaryingStencilTable<double>(0)) {
      Rows src{all.data(), stride}, dst{all.data() + static_cast<size_t>(total) * stride, stride};
      stencils->UpdateValues(src, dst);
    }
  return all;
}

// ---------------------------------------------------------------------------
// The shared set-up of one mesh.

// One boundary slot of a Ptex face (file comment of subdivision.h): the
// node there and the owners of that node and of the segment to the next slot.
struct Slot {
  int node = -1;
  int nodeOwner = -1, segmentOwner = -1;  // Ptex faces; -1: none (unrendered)
  uint8_t nodeOwnerSlot = 0, segmentOwnerSlot = 0;
  bool segmentReversed = false;
};

struct PtexFace {
  int face = 0;    // base face (uniform item)
  int domain = 1;  // 2: a whole quad over [0,2]^2; 1: sub-face or triangle over [0,1]^2
  int slots = 4;   // boundary slots: 8 for a whole quad, else 4
  int firstSlot = 0;
  int varying[4] = {};  // varying items at corners (0,0) (1,0) (0,1) (1,1)
  bool rendered = false;
  int firstPatch = 0, patchCount = 0;  // into MeshData::facePatches
  Bound3 bound;                        // camera space, of all its patches' points
};

struct PatchRef {
  int array, patch;
};

struct MeshData {
  bool triangles = false;  // Loop: Ptex faces are triangles
  std::unique_ptr<Far::PatchTable> table;
  std::unique_ptr<Far::PatchMap> map;
  std::vector<Vec3> points;  // camera space: base, refined and local points
  std::vector<PtexFace> faces;
  std::vector<Slot> slots;
  std::vector<PatchRef> facePatches;
  bool faceVarying = false;

  // Slot coordinates in a face's own parameters.
  static void SlotCoord(int domain, int slot, int* x, int* y) {
    static const int kQuad[8][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};
    static const int kUnit[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    if (domain == 2) {
      *x = kQuad[slot][0];
      *y = kQuad[slot][1];
    } else {
      *x = kUnit[slot][0];
      *y = kUnit[slot][1];
    }
  }

  // The patch of a face and its normalised Ptex coordinates at own
  // parameters (p, q); null for a face without patches.
  const Far::PatchTable::PatchHandle* Locate(int f, double p, double q, double* s,
                                             double* t) const {
    const PtexFace& pf = faces[f];
    if (triangles) {
      *s = std::clamp(p * (1.0 - q), 0.0, 1.0);
      *t = std::clamp(q, 0.0, 1.0);
    } else {
      *s = std::clamp(p / pf.domain, 0.0, 1.0);
      *t = std::clamp(q / pf.domain, 0.0, 1.0);
    }
    return map->FindPatch(f, *s, *t);
  }

  // Position and derivatives along the face's own parameters at (p, q);
  // with `items`, also the control points and weights of the position.
  void Evaluate(int f, double p, double q, Vec3* P, Vec3* Dp, Vec3* Dq, int* count = nullptr,
                int* items = nullptr, double* weights = nullptr) const {
    double s, t;
    const Far::PatchTable::PatchHandle* h = Locate(f, p, q, &s, &t);
    if (!h) {
      *P = *Dp = *Dq = Vec3(0.0);
      if (count) *count = 0;
      return;
    }
    double w[kMaxStencilItems], ws[kMaxStencilItems], wt[kMaxStencilItems];
    table->EvaluateBasis(*h, s, t, w, ws, wt);
    // EvaluateBasis scales derivatives by 2^depth of the patch, and a
    // sub-face of an n-gon starts at depth 1: per unit of the sub-face's own
    // parameters they are half that.
    const double scale = table->GetPatchParam(*h).NonQuadRoot() ? 0.5 : 1.0;
    Far::ConstIndexArray cvs = table->GetPatchVertices(*h);
    const int n = std::min(cvs.size(), kMaxStencilItems);
    Vec3 x(0.0), xs(0.0), xt(0.0);
    for (int i = 0; i < n; ++i) {
      const Vec3& c = points[cvs[i]];
      x += w[i] * c;
      xs += ws[i] * c;
      xt += wt[i] * c;
    }
    *P = x;
    xs *= scale;
    xt *= scale;
    if (triangles) {
      *Dp = (1.0 - q) * xs;
      *Dq = xt - p * xs;
    } else {
      const double d = faces[f].domain;
      *Dp = xs / d;
      *Dq = xt / d;
    }
    if (count) {
      *count = n;
      for (int i = 0; i < n; ++i) {
        items[i] = cvs[i];
        weights[i] = w[i];
      }
    }
  }

  // Facevarying items and weights at own parameters (p, q).
  int FaceVaryingStencil(int f, double p, double q, int* items, double* weights) const {
    double s, t;
    const Far::PatchTable::PatchHandle* h = Locate(f, p, q, &s, &t);
    if (!h) return 0;
    double w[kMaxStencilItems];
    table->EvaluateBasisFaceVarying(*h, s, t, w, nullptr, nullptr, nullptr, nullptr, nullptr, 0);
    Far::ConstIndexArray cvs = table->GetPatchFVarValues(*h, 0);
    const int n = std::min(cvs.size(), kMaxStencilItems);
    for (int i = 0; i < n; ++i) {
      items[i] = cvs[i];
      weights[i] = w[i];
    }
    return n;
  }
};

// Where a point of a face is evaluated (file comment of subdivision.h).
struct Canonical {
  enum Kind { Self, Edge, Node } kind = Self;
  int face = 0;
  double p = 0.0, q = 0.0;
  // Edge: the own and the owner's segment directions (unit axes) and
  // whether they run opposite ways.
  int dx = 0, dy = 0, ox = 0, oy = 0;
  bool reversed = false;
};

Canonical Canonicalize(const MeshData& m, int f, double p, double q) {
  Canonical c;
  c.face = f;
  c.p = p;
  c.q = q;
  const PtexFace& pf = m.faces[f];
  const double d = pf.domain;
  if (p > 0.0 && p < d && q > 0.0 && q < d) return c;
  p = std::clamp(p, 0.0, d);
  q = std::clamp(q, 0.0, d);
  int nodeSlot = -1;
  if (m.triangles && q >= 1.0) nodeSlot = 2;
  for (int s = 0; s < pf.slots && nodeSlot < 0; ++s) {
    int x, y;
    MeshData::SlotCoord(pf.domain, s, &x, &y);
    if (p == x && q == y) nodeSlot = s;
  }
  if (nodeSlot >= 0) {
    const Slot& slot = m.slots[pf.firstSlot + nodeSlot];
    if (slot.nodeOwner < 0 || (slot.nodeOwner == f && slot.nodeOwnerSlot == nodeSlot)) return c;
    c.kind = Canonical::Node;
    c.face = slot.nodeOwner;
    int x, y;
    MeshData::SlotCoord(m.faces[c.face].domain, slot.nodeOwnerSlot, &x, &y);
    c.p = x;
    c.q = y;
    return c;
  }
  for (int s = 0; s < pf.slots; ++s) {
    int ax, ay, bx, by;
    MeshData::SlotCoord(pf.domain, s, &ax, &ay);
    MeshData::SlotCoord(pf.domain, (s + 1) % pf.slots, &bx, &by);
    int dx = bx - ax, dy = by - ay;
    double lambda;
    if (dy == 0 && q == ay && (p - ax) * dx > 0.0 && (p - ax) * dx < 1.0)
      lambda = (p - ax) * dx;
    else if (dx == 0 && p == ax && (q - ay) * dy > 0.0 && (q - ay) * dy < 1.0)
      lambda = (q - ay) * dy;
    else
      continue;
    const Slot& slot = m.slots[pf.firstSlot + s];
    if (slot.segmentOwner < 0 || (slot.segmentOwner == f && slot.segmentOwnerSlot == s)) return c;
    const PtexFace& owner = m.faces[slot.segmentOwner];
    int cx, cy, ex, ey;
    MeshData::SlotCoord(owner.domain, slot.segmentOwnerSlot, &cx, &cy);
    MeshData::SlotCoord(owner.domain, (slot.segmentOwnerSlot + 1) % owner.slots, &ex, &ey);
    c.kind = Canonical::Edge;
    c.face = slot.segmentOwner;
    c.dx = dx;
    c.dy = dy;
    c.ox = ex - cx;
    c.oy = ey - cy;
    c.reversed = slot.segmentReversed;
    const double l = slot.segmentReversed ? 1.0 - lambda : lambda;
    c.p = c.ox == 0 ? cx : cx + (c.ox > 0 ? l : -l);
    c.q = c.oy == 0 ? cy : cy + (c.oy > 0 ? l : -l);
    return c;
  }
  return c;
}

// x * a + y * b for unit axis (x, y): a selection, exact.
Vec3 Axis(int x, const Vec3& a, int y, const Vec3& b) {
  if (x != 0) return x > 0 ? a : -a;
  return y > 0 ? b : -b;
}

// The owner's derivatives (Dp, Dq) of an edge point turned into the own frame.
void ToOwnFrame(const Canonical& c, Vec3* Dp, Vec3* Dq) {
  if (c.kind != Canonical::Edge) return;
  // Along the owner's segment, and into the owner's face (left of it).
  Vec3 along = Axis(c.ox, *Dp, c.oy, *Dq);
  Vec3 inward = Axis(-c.oy, *Dp, c.ox, *Dq);
  if (c.reversed) along = -along;
  Vec3 across = -inward;  // into the own face
  // Own derivatives: along = dx*Dp + dy*Dq, across = -dy*Dp + dx*Dq.
  if (c.dx != 0) {
    *Dp = c.dx > 0 ? along : -along;
    *Dq = c.dx > 0 ? across : -across;
  } else {
    *Dq = c.dy > 0 ? along : -along;
    *Dp = c.dy > 0 ? -across : across;
  }
}

// ---------------------------------------------------------------------------
// The pieces.

class SubdivisionFace final : public ParametricSurface {
 public:
  SubdivisionFace(std::shared_ptr<const SurfaceShared> shared, std::shared_ptr<const MeshData> mesh,
                  int face, const ParamRange& range)
      : ParametricSurface(std::move(shared), range), mesh_(std::move(mesh)), face_(face) {}

  Bound3 Bound() const override {
    const MeshData& m = *mesh_;
    const PtexFace& pf = m.faces[face_];
    const double d = pf.domain;
    const double s0 = range_.u0 / d, s1 = range_.u1 / d, t0 = range_.v0 / d, t1 = range_.v1 / d;
    Bound3 b;
    for (int k = 0; k < pf.patchCount; ++k) {
      const PatchRef& ref = m.facePatches[pf.firstPatch + k];
      if (!m.triangles) {
        Far::PatchParam param = m.table->GetPatchParam(ref.array, ref.patch);
        const double frac = param.GetParamFraction();
        const double u0 = param.GetU() * frac, v0 = param.GetV() * frac;
        if (u0 > s1 || u0 + frac < s0 || v0 > t1 || v0 + frac < t0) continue;
      }
      for (int cv : m.table->GetPatchVertices(ref.array, ref.patch)) b.Extend(m.points[cv]);
    }
    return Padded(b);
  }

 protected:
  double DomainU() const override { return mesh_->faces[face_].domain; }
  double DomainV() const override { return mesh_->faces[face_].domain; }

  // Dice evaluates a grid's geometry, then (with primitive variables) its
  // stencils at the same parameters: the basis weights and items the
  // geometry's evaluation found are kept per thread for that, not evaluated
  // again (the same numbers).
  struct EvaluatedGrid {
    std::weak_ptr<const MeshData> mesh;  ///< with face: whose grid this is (none: empty)
    int face = -1;
    std::vector<double> u, v;
    std::vector<Canonical> canonical;
    std::vector<int> count, items;
    std::vector<double> weights;
  };
  static EvaluatedGrid& Evaluated() {
    thread_local EvaluatedGrid grid;
    return grid;
  }
  static constexpr size_t kEvaluatedMax = 16384;  ///< larger grids are evaluated twice

  void EvaluateGeometry(const double* u, const double* v, size_t n, Vec3* P, Vec3* dPdu,
                        Vec3* dPdv) const override {
    const MeshData& m = *mesh_;
    EvaluatedGrid& e = Evaluated();
    e.mesh.reset();
    const bool keep = n <= kEvaluatedMax;
    if (keep) {
      e.u.assign(u, u + n);
      e.v.assign(v, v + n);
      e.canonical.resize(n);
      e.count.resize(n);
      e.items.resize(n * size_t(kMaxStencilItems));
      e.weights.resize(n * size_t(kMaxStencilItems));
    }
    for (size_t k = 0; k < n; ++k) {
      Canonical c = Canonicalize(m, face_, u[k], v[k]);
      if (keep) {
        e.canonical[k] = c;
        m.Evaluate(c.face, c.p, c.q, &P[k], &dPdu[k], &dPdv[k], &e.count[k], &e.items[k * size_t(kMaxStencilItems)],
                   &e.weights[k * size_t(kMaxStencilItems)]);
      } else {
        m.Evaluate(c.face, c.p, c.q, &P[k], &dPdu[k], &dPdv[k]);
      }
      ToOwnFrame(c, &dPdu[k], &dPdv[k]);
    }
    if (keep) {
      e.mesh = mesh_;
      e.face = face_;
    }
  }

  void BuildStencils(const double* u, const double* v, size_t n,
                     VertexStencil* out) const override {
    const MeshData& m = *mesh_;
    const PtexFace& own = m.faces[face_];
    const EvaluatedGrid& e = Evaluated();
    // The same mesh (its control block: never another mesh at a reused
    // address) and face at the same parameters: the same weights.
    const bool sameMesh = !e.mesh.expired() && !e.mesh.owner_before(mesh_) && !mesh_.owner_before(e.mesh);
    const bool kept = sameMesh && e.face == face_ && e.u.size() == n && std::equal(u, u + n, e.u.begin()) &&
                      std::equal(v, v + n, e.v.begin());
    for (size_t k = 0; k < n; ++k) {
      VertexStencil& st = out[k];
      const Canonical c = kept ? e.canonical[k] : Canonicalize(m, face_, u[k], v[k]);
      const PtexFace& owner = m.faces[c.face];
      if (kept) {
        st.vertexCount = e.count[k];
        std::copy_n(&e.items[k * size_t(kMaxStencilItems)], st.vertexCount, st.vertexItems);
        std::copy_n(&e.weights[k * size_t(kMaxStencilItems)], st.vertexCount, st.vertexWeights);
      } else {
        Vec3 P, Dp, Dq;
        m.Evaluate(c.face, c.p, c.q, &P, &Dp, &Dq, &st.vertexCount, st.vertexItems, st.vertexWeights);
      }
      for (int i = 0; i < 4; ++i) st.varying[i] = owner.varying[i];
      st.s = m.triangles ? c.p : c.p / owner.domain;
      st.t = m.triangles ? c.q : c.q / owner.domain;
      st.uniformIndex = own.face;
      if (m.faceVarying)
        st.faceVaryingCount =
            m.FaceVaryingStencil(face_, u[k], v[k], st.faceVaryingItems, st.faceVaryingWeights);
    }
  }

  std::unique_ptr<ParametricSurface> WithRange(const ParamRange& range) const override {
    return std::make_unique<SubdivisionFace>(shared_, mesh_, face_, range);
  }
  bool UsesTextureCoordinates() const override { return false; }

 private:
  std::shared_ptr<const MeshData> mesh_;
  int face_;
};

// The rendered Ptex faces [first, last) of a mesh.
class SubdivisionAggregate final : public PartRange {
 public:
  SubdivisionAggregate(std::shared_ptr<const SurfaceShared> shared,
                       std::shared_ptr<const MeshData> mesh, size_t first, size_t last)
      : PartRange(first, last), shared_(std::move(shared)), mesh_(std::move(mesh)) {}

  Bound3 Bound() const override {
    Bound3 b;
    for (size_t f = first_; f < last_; ++f)
      if (mesh_->faces[f].rendered) b.Extend(mesh_->faces[f].bound);
    return b;
  }

 private:
  std::unique_ptr<Primitive> WithParts(size_t first, size_t last) const override {
    return std::make_unique<SubdivisionAggregate>(shared_, mesh_, first, last);
  }
  void AppendPart(size_t f, std::vector<std::unique_ptr<Primitive>>& out) const override {
    const PtexFace& pf = mesh_->faces[f];
    if (!pf.rendered) return;
    out.push_back(std::make_unique<SubdivisionFace>(
        shared_, mesh_, static_cast<int>(f), ParamRange{0.0, double(pf.domain), 0.0, double(pf.domain)}));
  }

  std::shared_ptr<const SurfaceShared> shared_;
  std::shared_ptr<const MeshData> mesh_;
};

// ---------------------------------------------------------------------------
// Reading the request.

struct Tags {
  std::vector<int> creasePairs;
  std::vector<float> creaseWeights;
  std::vector<int> corners;
  std::vector<float> cornerWeights;
  std::vector<int> holes;
  int interpolateBoundary = 0;
  int faceVaryingBoundary = 1;
  bool propagateCorners = false;
  bool chaikin = false;
};

uint64_t EdgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

enum class TagId {
#define SUBDIVISION_TAG(id, name, minInts, maxInts, floats, meaning) id,
#include "primitives/subdivision_tags.def"
#undef SUBDIVISION_TAG
};

enum class TagFloats { None, PerVertex, PerEdge };

struct TagInfo {
  TagId id;
  const char* name;
  int minInts, maxInts;
  TagFloats floats;
};

constexpr TagInfo kTags[] = {
#define SUBDIVISION_TAG(id, name, minInts, maxInts, floats, meaning) \
  {TagId::id, name, minInts, maxInts, TagFloats::floats},
#include "primitives/subdivision_tags.def"
#undef SUBDIVISION_TAG
};

// What a tag's arguments must be, in words.
std::string TagShape(const TagInfo& t) {
  std::string ints = t.maxInts < 0 ? "at least " + std::to_string(t.minInts) + " integers"
                     : t.minInts == t.maxInts
                         ? std::to_string(t.minInts) + " integer" + (t.minInts == 1 ? "" : "s")
                         : "at most " + std::to_string(t.maxInts) + " integer";
  switch (t.floats) {
    case TagFloats::None:
      return ints + " and no floats";
    case TagFloats::PerVertex:
      return ints + " and one float or one per integer";
    case TagFloats::PerEdge:
      return ints + " and one float or one per pair of consecutive integers";
  }
  return ints;
}

// Reads the tags; malformed ones are reported and ignored.
void ReadTags(const rib::Request& r, const std::string& name, int vertices, int faces,
              const std::vector<uint64_t>& edges, Tags* tags, rib::DiagnosticSink& sink) {
  if (r.args.size() < 7) return;
  const std::vector<std::string>& names = r.args[3].strings;
  const std::vector<int>& nargs = r.args[4].ints;
  const std::vector<int>& ints = r.args[5].ints;
  const std::vector<float>& floats = r.args[6].floats;
  // PRMan's form: stringargs follow, and nargs holds three counts a tag.
  static const std::vector<std::string> kNoStrings;
  const std::vector<std::string>& strings = r.args.size() > 7 ? r.args[7].strings : kNoStrings;
  const size_t stride = r.args.size() > 7 ? 3 : 2;
  size_t io = 0, fo = 0, so = 0;
  for (size_t t = 0; t < names.size(); ++t) {
    const std::string& tag = names[t];
    const int ni = nargs[stride * t], nf = nargs[stride * t + 1], ns = stride == 3 ? nargs[stride * t + 2] : 0;
    const int* iv = ints.data() + io;
    const float* fv = floats.data() + fo;
    const std::string* sv = strings.data() + so;
    io += ni;
    fo += nf;
    so += ns;
    auto bad = [&](const std::string& why) {
      sink.Error(r.loc, name + ": tag \"" + tag + "\" " + why + " (got " + std::to_string(ni) +
                            " integers, " + std::to_string(nf) + " floats" +
                            (ns ? ", " + std::to_string(ns) + " strings" : std::string()) + "); ignored");
    };
    const TagInfo* info = nullptr;
    for (const TagInfo& k : kTags)
      if (tag == k.name) info = &k;
    if (!info) {
      if (tag == "vertexedit" || tag == "edgeedit" || tag == "faceedit")
        sink.Warning(r.loc, name + ": hierarchical edit tag \"" + tag +
                                "\" is not applied; the mesh renders as if it were not given");
      else
        sink.Warning(r.loc, name + ": unknown tag \"" + tag + "\"; ignored");
      continue;
    }
    const bool floatsOk = info->floats == TagFloats::None        ? nf == 0
                          : info->floats == TagFloats::PerVertex ? nf == 1 || nf == ni
                                                                 : nf == 1 || nf == ni - 1;
    // Only creasemethod takes a string ("normal" or "chaikin"), in place of its integer.
    const bool stringForm = info->id == TagId::CreaseMethod && ns == 1 && ni == 0;
    if (stringForm) {
      if (*sv != "normal" && *sv != "chaikin") {
        bad("takes \"normal\" or \"chaikin\", not \"" + *sv + "\"");
        continue;
      }
      tags->chaikin = *sv == "chaikin";
      continue;
    }
    if (ns != 0 || ni < info->minInts || (info->maxInts >= 0 && ni > info->maxInts) || !floatsOk) {
      bad("takes " + TagShape(*info));
      continue;
    }
    auto vertexOk = [&] {
      for (int i = 0; i < ni; ++i)
        if (iv[i] < 0 || iv[i] >= vertices) return false;
      return true;
    };
    auto sharpness = [](float s) { return std::isfinite(s) ? std::clamp(s, 0.0f, 10.0f) : 10.0f; };
    // The one-integer modes: the value, its largest allowed value.
    auto mode = [&](int most, int* out) {
      const int value = ni == 1 ? iv[0] : 1;
      if (value < 0 || value > most) {
        bad("value " + std::to_string(value) + " is not in 0.." + std::to_string(most));
        return;
      }
      *out = value;
    };
    switch (info->id) {
      case TagId::Crease:
        if (!vertexOk()) {
          bad("names a vertex out of range");
          break;
        }
        for (int i = 0; i + 1 < ni; ++i) {
          const uint64_t key = EdgeKey(iv[i], iv[i + 1]) << 1;
          auto it = std::lower_bound(edges.begin(), edges.end(), key);
          if (it == edges.end() || (*it >> 1) != (key >> 1)) {
            sink.Warning(r.loc, name + ": crease edge " + std::to_string(iv[i]) + "-" +
                                    std::to_string(iv[i + 1]) +
                                    " is not an edge of the mesh; ignored");
            continue;
          }
          tags->creasePairs.push_back(iv[i]);
          tags->creasePairs.push_back(iv[i + 1]);
          tags->creaseWeights.push_back(sharpness(fv[nf == 1 ? 0 : i]));
        }
        break;
      case TagId::Corner:
        if (!vertexOk()) {
          bad("names a vertex out of range");
          break;
        }
        for (int i = 0; i < ni; ++i) {
          tags->corners.push_back(iv[i]);
          tags->cornerWeights.push_back(sharpness(fv[nf == 1 ? 0 : i]));
        }
        break;
      case TagId::Hole: {
        bool ok = true;
        for (int i = 0; i < ni; ++i) ok = ok && iv[i] >= 0 && iv[i] < faces;
        if (!ok)
          bad("names a face out of range");
        else
          tags->holes.insert(tags->holes.end(), iv, iv + ni);
        break;
      }
      case TagId::InterpolateBoundary:
        mode(2, &tags->interpolateBoundary);
        break;
      case TagId::FaceVaryingInterpolateBoundary:
        mode(3, &tags->faceVaryingBoundary);
        break;
      case TagId::FaceVaryingPropagateCorners: {
        int value = tags->propagateCorners ? 1 : 0;
        mode(1, &value);
        tags->propagateCorners = value != 0;
        break;
      }
      case TagId::CreaseMethod: {
        int value = tags->chaikin ? 1 : 0;
        mode(1, &value);
        tags->chaikin = value != 0;
        break;
      }
    }
  }
}

bool IsFaceVarying(const PrimVar& var) {
  return var.decl.storage == rib::StorageClass::FaceVarying ||
         var.decl.storage == rib::StorageClass::FaceVertex;
}

}  // namespace

std::unique_ptr<Primitive> SubdivisionMesh::Create(const rib::Request& request,
                                                   const PrimitiveSetup& setup,
                                                   rib::DiagnosticSink& sink) {
  std::string name(rib::RequestName(request.id));
  if (request.args.size() < 3 || request.args[0].strings.empty()) {
    sink.Error(request.loc, name + ": needs a scheme, nvertices and vertices");
    return nullptr;
  }
  const std::string& schemeName = request.S(0);
  name += " \"" + schemeName + "\"";
  if (!setup.name.empty()) name += " (\"" + setup.name + "\")";
  Sdc::SchemeType scheme;
  if (schemeName == "catmull-clark")
    scheme = Sdc::SCHEME_CATMARK;
  else if (schemeName == "loop")
    scheme = Sdc::SCHEME_LOOP;
  else if (schemeName == "bilinear")
    scheme = Sdc::SCHEME_BILINEAR;
  else {
    sink.Error(request.loc, name + ": unknown scheme; the mesh is not rendered");
    return nullptr;
  }
  if (request.args.size() > 3 && request.args.size() < 7) {
    sink.Error(request.loc, name + ": tags need nargs, intargs and floatargs");
    return nullptr;
  }
  const std::vector<int>& nverts = request.args[1].ints;
  const std::vector<int>& verts = request.args[2].ints;
  if (nverts.empty()) {
    sink.Error(request.loc, name + ": the mesh has no faces");
    return nullptr;
  }
  for (size_t f = 0; f < nverts.size(); ++f)
    if (nverts[f] < 3) {
      sink.Error(request.loc, name + ": face " + std::to_string(f) + " has " +
                                  std::to_string(nverts[f]) +
                                  " vertices (at least 3 needed); the mesh is not rendered");
      return nullptr;
    }
  rib::StorageCounts counts;
  std::string error;
  if (!rib::ComputeStorageCounts(request, setup.uStep, setup.vStep, &counts, &error)) {
    sink.Error(request.loc, name + ": " + error);
    return nullptr;
  }
  const rib::Parameter* position = request.Find("P");
  const int nVertices = static_cast<int>(counts.vertex);
  if (!position || position->decl.storage != rib::StorageClass::Vertex ||
      position->floats.size() != static_cast<size_t>(nVertices) * 3 || nVertices <= 0) {
    sink.Error(request.loc,
               name + ": needs " + std::to_string(nVertices) + " vertex positions in P");
    return nullptr;
  }
  for (float x : position->floats)
    if (!std::isfinite(x)) {
      sink.Error(request.loc, name + ": a position is not finite; the mesh is not rendered");
      return nullptr;
    }
  const int nFaces = static_cast<int>(nverts.size());
  if (scheme == Sdc::SCHEME_LOOP)
    for (int f = 0; f < nFaces; ++f)
      if (nverts[f] != 3) {
        sink.Error(request.loc, name + ": face " + std::to_string(f) +
                                    " is not a triangle (the loop scheme takes triangles only); "
                                    "the mesh is not rendered");
        return nullptr;
      }

  // Manifold: every edge has at most two faces, which run it in opposite
  // directions. Directed edges sorted by their undirected key (low bit: the
  // direction), so that equal edges are neighbours.
  std::vector<uint64_t> edges;  // EdgeKey << 1 | (a > b)
  {
    edges.reserve(verts.size());
    size_t at = 0;
    for (int f = 0; f < nFaces; ++f) {
      const int n = nverts[f];
      for (int i = 0; i < n; ++i) {
        int a = verts[at + i], b = verts[at + (i + 1) % n];
        if (a == b) {
          sink.Error(request.loc, name + ": face " + std::to_string(f) + " repeats vertex " +
                                      std::to_string(a) + "; the mesh is not rendered");
          return nullptr;
        }
        edges.push_back(EdgeKey(a, b) << 1 | (a > b ? 1u : 0u));
      }
      at += n;
    }
    std::sort(edges.begin(), edges.end());
    auto ends = [](uint64_t key) {
      return std::to_string(key >> 33) + "-" + std::to_string((key >> 1) & 0xffffffffu);
    };
    for (size_t i = 0; i + 1 < edges.size(); ++i) {
      if (i + 2 < edges.size() && (edges[i] >> 1) == (edges[i + 2] >> 1)) {
        sink.Error(request.loc, name + ": non-manifold topology: edge " + ends(edges[i]) +
                                    " has more than two faces; the mesh is not rendered");
        return nullptr;
      }
      if (edges[i] == edges[i + 1]) {
        sink.Error(
            request.loc,
            name + ": non-manifold topology: two faces run edge " + ends(edges[i]) +
                " in the same direction (inconsistent orientation); the mesh is not rendered");
        return nullptr;
      }
    }
  }

  Tags tags;
  ReadTags(request, name, nVertices, nFaces, edges, &tags, sink);
  std::vector<uint64_t>().swap(edges);

  PrimVarSet vars;
  ReadPrimVars(request, counts, true, &vars, sink);

  // Facevarying channel 0: face-vertices share a value where they are on
  // the same vertex and every facevarying variable agrees there.
  std::vector<PrimVar*> fvVars;
  for (PrimVar& v : vars.vars)
    if (IsFaceVarying(v) && v.decl.type != rib::DataType::String) fvVars.push_back(&v);
  for (PrimVar& v : vars.standard)
    if (IsFaceVarying(v)) fvVars.push_back(&v);
  std::vector<int> fvIndices;
  std::vector<int> fvFirst;  // per channel value: a face-vertex that has it
  if (!fvVars.empty()) {
    fvIndices.resize(verts.size());
    std::vector<std::vector<int>> byVertex(static_cast<size_t>(nVertices));
    auto same = [&](size_t a, size_t b) {
      for (const PrimVar* v : fvVars) {
        const int c = v->Components();
        for (int k = 0; k < c; ++k)
          if (v->values[a * c + k] != v->values[b * c + k]) return false;
      }
      return true;
    };
    for (size_t i = 0; i < verts.size(); ++i) {
      int found = -1;
      for (int value : byVertex[verts[i]])
        if (same(static_cast<size_t>(fvFirst[value]), i)) {
          found = value;
          break;
        }
      if (found < 0) {
        found = static_cast<int>(fvFirst.size());
        fvFirst.push_back(static_cast<int>(i));
        byVertex[verts[i]].push_back(found);
      }
      fvIndices[i] = found;
    }
  }

  InstallOsdCallbacks();
  std::string messages;
  osdMessages = &messages;
  struct Reset {
    ~Reset() { osdMessages = nullptr; }
  } reset;

  auto mesh = std::make_shared<MeshData>();
  mesh->triangles = scheme == Sdc::SCHEME_LOOP;
  mesh->faceVarying = !fvVars.empty();
  std::unique_ptr<Far::TopologyRefiner> refiner;
  try {
    Far::TopologyDescriptor desc;
    desc.numVertices = nVertices;
    desc.numFaces = nFaces;
    desc.numVertsPerFace = nverts.data();
    desc.vertIndicesPerFace = verts.data();
    desc.numCreases = static_cast<int>(tags.creaseWeights.size());
    desc.creaseVertexIndexPairs = tags.creasePairs.data();
    desc.creaseWeights = tags.creaseWeights.data();
    desc.numCorners = static_cast<int>(tags.corners.size());
    desc.cornerVertexIndices = tags.corners.data();
    desc.cornerWeights = tags.cornerWeights.data();
    desc.numHoles = static_cast<int>(tags.holes.size());
    desc.holeIndices = tags.holes.data();
    Far::TopologyDescriptor::FVarChannel channel;
    if (mesh->faceVarying) {
      channel.numValues = static_cast<int>(fvFirst.size());
      channel.valueIndices = fvIndices.data();
      desc.numFVarChannels = 1;
      desc.fvarChannels = &channel;
    }
    Sdc::Options options;
    options.SetVtxBoundaryInterpolation(
        tags.interpolateBoundary == 0   ? Sdc::Options::VTX_BOUNDARY_NONE
        : tags.interpolateBoundary == 1 ? Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER
                                        : Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    static const Sdc::Options::FVarLinearInterpolation kFVar[4] = {
        Sdc::Options::FVAR_LINEAR_NONE, Sdc::Options::FVAR_LINEAR_CORNERS_ONLY,
        Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1, Sdc::Options::FVAR_LINEAR_BOUNDARIES};
    Sdc::Options::FVarLinearInterpolation fvar = kFVar[tags.faceVaryingBoundary];
    if (fvar == Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1 && tags.propagateCorners)
      fvar = Sdc::Options::FVAR_LINEAR_CORNERS_PLUS2;
    options.SetFVarLinearInterpolation(fvar);
    options.SetCreasingMethod(tags.chaikin ? Sdc::Options::CREASE_CHAIKIN
                                           : Sdc::Options::CREASE_UNIFORM);
    refiner.reset(Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Create(
        desc, Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Options(scheme, options)));
    if (!refiner) {
      sink.Error(request.loc, name + ": OpenSubdiv rejects the topology" +
                                  (messages.empty() ? std::string() : ": " + messages) +
                                  "; the mesh is not rendered");
      return nullptr;
    }
    Far::PatchTableFactory::Options patchOptions(kSharpIsolationLevel);
    patchOptions.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
    patchOptions.useInfSharpPatch = true;
    patchOptions.generateVaryingTables = false;
    patchOptions.SetPatchPrecision<double>();
    if (mesh->faceVarying) {
      patchOptions.generateFVarTables = true;
      patchOptions.generateFVarLegacyLinearPatches = false;
      patchOptions.SetFVarPatchPrecision<double>();
    }
    Far::TopologyRefiner::AdaptiveOptions adaptive = patchOptions.GetRefineAdaptiveOptions();
    adaptive.SetSecondaryLevel(kSmoothIsolationLevel);
    refiner->RefineAdaptive(adaptive);
    mesh->table.reset(Far::PatchTableFactory::Create(*refiner, patchOptions));
    if (!mesh->table) {
      sink.Error(request.loc, name + ": OpenSubdiv made no patches" +
                                  (messages.empty() ? std::string() : ": " + messages));
      return nullptr;
    }
    mesh->map = std::make_unique<Far::PatchMap>(*mesh->table);

    // Positions, to camera space.
    {
      std::vector<double> base(position->floats.begin(), position->floats.end());
      std::vector<double> all = RefineVertex(*refiner, *mesh->table, base.data(), 3);
      mesh->points.resize(all.size() / 3);
      for (size_t k = 0; k < mesh->points.size(); ++k)
        mesh->points[k] =
            setup.cameraFromObject.TransformPoint(Vec3(all[3 * k], all[3 * k + 1], all[3 * k + 2]));
    }

    const Far::TopologyLevel& level = refiner->GetLevel(0);
    const int nEdges = level.GetNumEdges();
    auto refineVar = [&](PrimVar& v) {
      const int c = v.Components();
      if (c <= 0 || v.decl.type == rib::DataType::String) return;
      std::vector<double> base(v.values.begin(), v.values.end());
      std::vector<double> all;
      if (v.decl.storage == rib::StorageClass::Vertex) {
        all = RefineVertex(*refiner, *mesh->table, base.data(), c);
      } else if (IsFaceVarying(v)) {
        std::vector<double> values(fvFirst.size() * c);
        for (size_t j = 0; j < fvFirst.size(); ++j)
          for (int k = 0; k < c; ++k)
            values[j * c + k] = base[static_cast<size_t>(fvFirst[j]) * c + k];
        all = RefineFaceVarying(*refiner, *mesh->table, values.data(), c);
      } else if (v.decl.storage == rib::StorageClass::Varying) {
        // Then the midpoint of every edge and the centroid of every face.
        all = base;
        all.resize(static_cast<size_t>(nVertices + nEdges + nFaces) * c, 0.0);
        for (int e = 0; e < nEdges; ++e) {
          Far::ConstIndexArray ev = level.GetEdgeVertices(e);
          for (int k = 0; k < c; ++k)
            all[static_cast<size_t>(nVertices + e) * c + k] =
                0.5 * (base[ev[0] * c + k] + base[ev[1] * c + k]);
        }
        for (int f = 0; f < nFaces; ++f) {
          Far::ConstIndexArray fv = level.GetFaceVertices(f);
          for (int k = 0; k < c; ++k) {
            double sum = 0.0;
            for (int i = 0; i < fv.size(); ++i) sum += base[fv[i] * c + k];
            all[static_cast<size_t>(nVertices + nEdges + f) * c + k] = sum / fv.size();
          }
        }
      } else {
        return;
      }
      v.values.assign(all.begin(), all.end());
    };
    for (PrimVar& v : vars.vars) refineVar(v);
    for (PrimVar& v : vars.standard) refineVar(v);

    // Ptex faces, their slots and their patches. Each slot's segment gets a
    // dense index: half of base edge e (the half at its first or second
    // vertex) 2e or 2e+1, a whole edge (Loop) e, the spoke of an n-gon from
    // the midpoint of sub-face k's edge to the centroid 2 nEdges + k's Ptex id.
    Far::PtexIndices ptex(*refiner);
    const int nPtex = ptex.GetNumFaces();
    mesh->faces.resize(nPtex);
    std::vector<int32_t> segmentOf;  // per slot, -1: degenerate
    if (2 * int64_t(nEdges) + nPtex + nVertices + nFaces >= int64_t(1) << 31) {
      sink.Error(request.loc,
                 name + ": the mesh is too large (2^31 edges, faces and vertices at most)");
      return nullptr;
    }
    auto half = [&](int e, int vertex) -> int32_t {
      return 2 * e + (level.GetEdgeVertices(e)[0] == vertex ? 0 : 1);
    };
    for (int f = 0; f < nFaces; ++f) {
      Far::ConstIndexArray fv = level.GetFaceVertices(f);
      Far::ConstIndexArray fe = level.GetFaceEdges(f);
      const int n = fv.size();
      const int first = ptex.GetFaceId(f);
      const bool whole = mesh->triangles || n == 4;
      for (int k = 0; k < (whole ? 1 : n); ++k) {
        PtexFace& pf = mesh->faces[first + k];
        pf.face = f;
        pf.domain = !mesh->triangles && n == 4 ? 2 : 1;
        pf.slots = pf.domain == 2 ? 8 : 4;
        pf.firstSlot = static_cast<int>(mesh->slots.size());
        const int mid = nVertices, centre = nVertices + nEdges;
        int nodes[8];
        int32_t segments[8];
        if (mesh->triangles) {
          const int list[4] = {fv[0], fv[1], fv[2], fv[2]};
          const int32_t seg[4] = {fe[0], fe[1], -1, fe[2]};
          std::copy(list, list + 4, nodes);
          std::copy(seg, seg + 4, segments);
          pf.varying[0] = fv[0], pf.varying[1] = fv[1], pf.varying[2] = fv[2],
          pf.varying[3] = fv[2];
        } else if (n == 4) {
          for (int c = 0; c < 4; ++c) {
            nodes[2 * c] = fv[c];
            nodes[2 * c + 1] = mid + fe[c];
            segments[2 * c] = half(fe[c], fv[c]);
            segments[2 * c + 1] = half(fe[c], fv[(c + 1) % 4]);
          }
          pf.varying[0] = fv[0], pf.varying[1] = fv[1], pf.varying[2] = fv[3],
          pf.varying[3] = fv[2];
        } else {
          const int prev = (k + n - 1) % n;
          const int list[4] = {fv[k], mid + fe[k], centre + f, mid + fe[prev]};
          const int32_t seg[4] = {half(fe[k], fv[k]), 2 * nEdges + first + k,
                                  2 * nEdges + first + prev, half(fe[prev], fv[k])};
          std::copy(list, list + 4, nodes);
          std::copy(seg, seg + 4, segments);
          pf.varying[0] = fv[k], pf.varying[1] = mid + fe[k], pf.varying[2] = mid + fe[prev],
          pf.varying[3] = centre + f;
        }
        for (int c = 0; c < pf.slots; ++c) {
          Slot slot;
          slot.node = nodes[c];
          mesh->slots.push_back(slot);
          segmentOf.push_back(segments[c]);
        }
        double st = mesh->triangles ? 1.0 / 3.0 : 0.5;
        pf.rendered = !level.IsFaceHole(f) && mesh->map->FindPatch(first + k, st, st) != nullptr;
      }
    }
    refiner.reset();  // all that needs the topology is done

    // The patches of each Ptex face, in one array (a counting sort).
    {
      std::vector<int> count(static_cast<size_t>(nPtex) + 1, 0);
      for (int a = 0; a < mesh->table->GetNumPatchArrays(); ++a)
        for (int p = 0; p < mesh->table->GetNumPatches(a); ++p) {
          int id = mesh->table->GetPatchParam(a, p).GetFaceId();
          if (id >= 0 && id < nPtex) ++count[id + 1];
        }
      for (int f = 0; f < nPtex; ++f) count[f + 1] += count[f];
      mesh->facePatches.resize(count[nPtex]);
      std::vector<int> fill(count.begin(), count.end() - 1);
      for (int a = 0; a < mesh->table->GetNumPatchArrays(); ++a)
        for (int p = 0; p < mesh->table->GetNumPatches(a); ++p) {
          int id = mesh->table->GetPatchParam(a, p).GetFaceId();
          if (id >= 0 && id < nPtex) mesh->facePatches[fill[id]++] = {a, p};
        }
      for (int f = 0; f < nPtex; ++f) {
        PtexFace& pf = mesh->faces[f];
        pf.firstPatch = count[f];
        pf.patchCount = count[f + 1] - count[f];
        for (int k = 0; k < pf.patchCount; ++k) {
          const PatchRef& ref = mesh->facePatches[pf.firstPatch + k];
          for (int cv : mesh->table->GetPatchVertices(ref.array, ref.patch))
            pf.bound.Extend(mesh->points[cv]);
        }
        pf.bound = Padded(pf.bound);
        if (pf.patchCount == 0) pf.rendered = false;
      }
    }

    // Owners: of each node the lowest rendered face (preferring a slot
    // where a triangle is not degenerate), of each segment the lowest
    // rendered face; packed so that the smallest number wins.
    constexpr uint64_t kNone = ~uint64_t(0);
    std::vector<uint64_t> nodeOwner(static_cast<size_t>(nVertices + nEdges + nFaces), kNone);
    std::vector<uint64_t> segmentOwner(
        mesh->triangles ? size_t(nEdges) : 2 * size_t(nEdges) + nPtex, kNone);
    for (int f = 0; f < nPtex; ++f) {
      const PtexFace& pf = mesh->faces[f];
      if (!pf.rendered) continue;
      for (int c = 0; c < pf.slots; ++c) {
        const uint64_t rank = mesh->triangles && c >= 2 ? 1 : 0;
        const uint64_t packed = uint64_t(f) << 8 | uint64_t(c);
        uint64_t& node = nodeOwner[mesh->slots[pf.firstSlot + c].node];
        node = std::min(node, rank << 40 | packed);
        const int32_t segment = segmentOf[pf.firstSlot + c];
        if (segment >= 0) segmentOwner[segment] = std::min(segmentOwner[segment], packed);
      }
    }
    for (int f = 0; f < nPtex; ++f) {
      const PtexFace& pf = mesh->faces[f];
      for (int c = 0; c < pf.slots; ++c) {
        Slot& slot = mesh->slots[pf.firstSlot + c];
        if (const uint64_t node = nodeOwner[slot.node]; node != kNone) {
          slot.nodeOwner = static_cast<int>((node >> 8) & 0xffffffffu);
          slot.nodeOwnerSlot = static_cast<uint8_t>(node & 0xff);
        }
        const int32_t segment = segmentOf[pf.firstSlot + c];
        if (segment < 0 || segmentOwner[segment] == kNone) continue;
        const uint64_t owner = segmentOwner[segment];
        slot.segmentOwner = static_cast<int>(owner >> 8);
        slot.segmentOwnerSlot = static_cast<uint8_t>(owner & 0xff);
        const PtexFace& of = mesh->faces[slot.segmentOwner];
        slot.segmentReversed = mesh->slots[of.firstSlot + slot.segmentOwnerSlot].node != slot.node;
      }
    }
  } catch (const std::exception& e) {
    sink.Error(request.loc, name + ": " + e.what() + "; the mesh is not rendered");
    return nullptr;
  }

  int rendered = 0;
  for (const PtexFace& pf : mesh->faces) rendered += pf.rendered ? 1 : 0;
  if (rendered == 0) {
    sink.Warning(
        request.loc,
        name + ": no face to render (holes, or boundary faces without interpolateboundary)");
    return nullptr;
  }
  auto shared = std::make_shared<SurfaceShared>();
  shared->Init(setup, std::move(vars));
  const size_t nPtex = mesh->faces.size();
  return std::make_unique<SubdivisionAggregate>(shared, std::move(mesh), 0, nPtex);
}

}  // namespace primitives

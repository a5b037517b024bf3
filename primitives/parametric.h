#pragma once
// The shared machinery of parametric surfaces (quadrics, patches, polygon
// pieces): a parameter rectangle of the original surface, midpoint
// splitting, and a Dice that evaluates every vertex from its original
// parameters (see primitive.h, "Crack prevention").
//
// Normals. Ng = dPdu ^ dPdv in camera space (flipped by setup.flipNormals).
// Where that cross product vanishes (sphere poles, cone apex, a bilinear
// patch with coincident corners) both derivatives are re-evaluated at a
// nearby parameter, InwardOffset() (by default DegenerateOffset()) inward along the other
// direction (along v when dPdu is the shorter derivative, else along u), and
// Ng is their cross product; where that agrees (within 2.6 degrees) with the
// same evaluated at DegenerateStart() (the start of the patch) along the degenerate direction,
// that one is used instead, so that all the vertices that are one point
// with one normal (a sphere's pole) share it exactly and stay one point when
// displaced (a cusp such as a cone's apex keeps a normal per side). If that
// too vanishes the family's FallbackNormal() is used. The dPdu/dPdv planes keep their true values.

#include <memory>
#include <vector>

#include "primitives/primitive.h"
#include "primitives/primvars.h"

namespace primitives {

/// A rectangle of parameter space.
struct ParamRange {
  double u0 = 0.0, u1 = 1.0, v0 = 0.0, v1 = 1.0;
};

/// What every piece of one surface shares: the setup and its variables.
struct SurfaceShared {
  PrimitiveSetup setup;
  Matrix4 normalMatrix;  ///< inverse transpose of setup.cameraFromObject
  PrimVarSet vars;

  /// Fills normalMatrix from setup.
  void Init(const PrimitiveSetup& s, PrimVarSet v);
};

/// The vertices EvaluateGeometry gets from a grid come row by row, mostly
/// one v per row: the length of the first row (n when every v is the same).
/// An evaluator may take what depends on u alone from vertex k - RowLength
/// when u[k] equals u there, and what depends on v alone from the vertex
/// before when v[k] equals v there (a seam moves a row's first and last
/// vertex to v of their own, and a first or last row's vertices to u of
/// their own: Lattice::edges).
inline size_t RowLength(const double* v, size_t n) {
  for (size_t k = 1; k < n; ++k)
    if (v[k] != v[0]) return k;
  return n;
}

/// A surface over [0, DomainU()] x [0, DomainV()] restricted to a range.
class ParametricSurface : public Primitive {
 public:
  void Split(SplitDirection direction, std::vector<std::unique_ptr<Primitive>>& out) const override;
  /// Dices at nu x nv; with SetLattice (and nu + 1, nv + 1 matching its
  /// sizes) at the lattice's parameters, else at nu, nv even steps.
  void Dice(int nu, int nv, const GridFields& wanted, Grid& out) const override;
  /// Column and row parameters (the surface's own, increasing, first and
  /// last the range's ends) for Dice, instead of even steps: a grid whose
  /// edges must hold its neighbours' vertices (the pipeline's dicing plan).
  /// The shaders' du, dv stay the mean steps. Not kept by Split.
  struct Lattice {
    std::vector<double> u, v;
    /// Where a seam moves a boundary line's vertices off the columns (rows):
    /// the u of each vertex of the first row (u[0], at v.front()) and the
    /// last (u[1], at v.back()), the v of each vertex of the first column
    /// (v[0], at u.front()) and the last (v[1]); empty when the line keeps
    /// the columns' (rows') parameters. Same sizes as u (v), the same ends.
    struct Edges {
      std::vector<double> u[2], v[2];
    };
    std::unique_ptr<Edges> edges;  ///< null when no line moved (most leaves: kept small)
  };
  void SetLattice(std::shared_ptr<const Lattice> lattice) { lattice_ = std::move(lattice); }
  /// The parameter rectangle of this piece (in the surface's own parameters).
  const ParamRange& Range() const { return range_; }
  /// True when the piece is longer along u than along v in camera space.
  bool LongerInU() const;

 protected:
  ParametricSurface(std::shared_ptr<const SurfaceShared> shared, const ParamRange& range)
      : shared_(std::move(shared)), range_(range) {}

  /// Upper ends of the parameter domain (the grid's u = param / DomainU()).
  virtual double DomainU() const { return 1.0; }
  virtual double DomainV() const { return 1.0; }
  /// Evaluates P and its derivatives along the surface's own parameters at n
  /// points, in camera space.
  virtual void EvaluateGeometry(const double* u, const double* v, size_t n, Vec3* P, Vec3* dPdu,
                                Vec3* dPdv) const = 0;
  /// Describes how each of the n points reads primitive variables.
  virtual void BuildStencils(const double* u, const double* v, size_t n,
                             VertexStencil* out) const = 0;
  /// A piece of the same surface over another range.
  virtual std::unique_ptr<ParametricSurface> WithRange(const ParamRange& range) const = 0;
  /// Where to cut the range in u (or v): by default its midpoint.
  virtual double SplitPoint(bool alongU) const;
  /// The shaders' u (and v) at a parameter of the surface: by default
  /// param / DomainU(). The grid's u, v, du, dv and (without
  /// TextureCoordinates) default s, t are these; dPdu, dPdv are
  /// EvaluateGeometry's derivatives times DomainU(), DomainV().
  virtual double ShaderU(double param) const { return param / DomainU(); }
  virtual double ShaderV(double param) const { return param / DomainV(); }
  /// The shaders' du (dv) of a grid of n micropolygons along u (v).
  virtual double ShaderStepU(int n) const { return (range_.u1 - range_.u0) / n / DomainU(); }
  virtual double ShaderStepV(int n) const { return (range_.v1 - range_.v0) / n / DomainV(); }
  /// True when default s,t come from TextureCoordinates (else s=u, t=v).
  virtual bool UsesTextureCoordinates() const { return true; }
  /// The normal (camera space, before flipping) used where even the offset
  /// derivatives are degenerate; zero for none.
  virtual Vec3 FallbackNormal() const { return Vec3(0.0); }
  /// How far (in parameter units: a quadric or one patch spans 1) degenerate
  /// normals look inward.
  static constexpr double DegenerateOffset() { return 1.0 / 4096.0; }

  /// The signed step from parameter x (along u or v) a little inward, where
  /// degenerate normals are re-evaluated: by default DegenerateOffset(),
  /// towards the middle of [0, DomainU()] (or V).
  virtual double InwardOffset(double x, bool alongU) const;
  /// Where along u (or v) the shared normal of a degenerate edge through x
  /// is evaluated: by default the start of x's patch (floor, within the domain).
  virtual double DegenerateStart(double x, bool alongU) const;

  /// The direction Split(Auto) cuts: by default the longer side in camera space.
  virtual bool AutoSplitAlongU() const { return LongerInU(); }

  std::shared_ptr<const SurfaceShared> shared_;
  ParamRange range_;
  std::shared_ptr<const Lattice> lattice_;
};

/// The parts [first, last) of one primitive (a mesh's faces): while it holds
/// more than kLeafParts it splits into two halves, so that the pipeline can
/// cull large parts of a big mesh at once, and then into its parts. A family
/// says how to bound its range, how to make a range, and what one part is.
class PartRange : public Primitive {
 public:
  bool Diceable() const final { return false; }
  void Split(SplitDirection direction, std::vector<std::unique_ptr<Primitive>>& out) const final;
  void Dice(int, int, const GridFields&, Grid& out) const final { out.Reset(0, 0, 0); }

 protected:
  static constexpr size_t kLeafParts = 8;
  PartRange(size_t first, size_t last) : first_(first), last_(last) {}
  /// The same primitive's parts [first, last).
  virtual std::unique_ptr<Primitive> WithParts(size_t first, size_t last) const = 0;
  /// Appends part i (nothing when the part is not rendered).
  virtual void AppendPart(size_t i, std::vector<std::unique_ptr<Primitive>>& out) const = 0;

  size_t first_, last_;
};

/// b grown by a millionth of its largest coordinate (and a tiny absolute
/// amount), so that rounding in the camera transform cannot put a point of
/// the surface just outside the bound of its control points.
Bound3 Padded(const Bound3& b);

/// The bilinear blend (1-t)*((1-s)*a + s*b) + t*((1-s)*c + s*d) of corners
/// (0,0) (1,0) (0,1) (1,1); symmetric along each edge (see primitive.h).
inline Vec3 BilinearBlend(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, double s,
                          double t) {
  Vec3 bottom = (1.0 - s) * a + s * b;
  Vec3 top = (1.0 - s) * c + s * d;
  return (1.0 - t) * bottom + t * top;
}

}  // namespace primitives

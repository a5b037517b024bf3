#pragma once
// The interface every primitive family implements: bound, split, dice.
//
// A primitive lives in camera space. The pipeline bounds it, splits it until
// it is small enough on screen, then dices it into a Grid. To choose a split
// direction or dice rates it may dice a coarse grid of P itself
// (Dice(4, 4, GridFields(GridField::P), grid)) and measure it in raster space.
//
// Crack prevention. A parametric piece is its parameter rectangle
// [u0,u1] x [v0,v1] of the ORIGINAL primitive (a patch mesh: of the whole
// mesh, with integer patch boundaries). Splits cut at the exact midpoint (or
// at a patch boundary), so ranges are dyadic and exact. Vertex (i, j) of a
// grid evaluates the surface at u = (1 - i/nu)*u0 + (i/nu)*u1 (likewise v),
// which is exactly u0 at i = 0 and exactly u1 at i = nu; the surface is then
// evaluated from that original parameter alone. Two neighbours therefore
// compute bit-identical vertices at the same parameters of their shared
// edge: with the same number of micropolygons along it, or at the vertices
// of the coarser side, which the finer dices too (ParametricSurface::Lattice
// and its boundary lines; the pipeline's dicing plan, reyes/pipeline/
// dicing.h, gives neighbours different counts and snaps the vertices between).
// Polygons become bilinear patches whose edges are evaluated as
// (1-t)*a + t*b, which is symmetric in (a, b) when t and 1-t are exact, so
// pieces sharing an edge (even traversed in opposite directions) agree there
// too when the rate along it is a power of two. A full 360-degree quadric
// sweep and a periodic patch mesh close their seams exactly the same way.

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "reyes/core/bound3.h"
#include "reyes/core/grid.h"
#include "reyes/core/matrix4.h"
#include "reyes/core/trim_curves.h"
#include "reyes/core/vec.h"
#include "rib/request.h"

namespace primitives {

using reyes::Bound3;
using reyes::Color;
using reyes::Grid;
using reyes::GridField;
using reyes::GridFields;
using reyes::Matrix4;
using reyes::Vec3;

/// What a primitive needs from the graphics state at its call.
struct PrimitiveSetup {
  Matrix4 cameraFromObject;  ///< p_camera = p_object · cameraFromObject
  Matrix4 uBasis;            ///< Basis in u (row-vector RiBasis matrix); default bezier
  Matrix4 vBasis;            ///< Basis in v; default bezier
  int uStep = 3;             ///< basis step in u
  int vStep = 3;             ///< basis step in v
  /// Flip dPdu ^ dPdv; the graphics state decides (reyes::FlipsCameraSpaceNormals).
  bool flipNormals = false;
  /// TextureCoordinates s1 t1 s2 t2 s3 t3 s4 t4 (corners (0,0) (1,0) (0,1) (1,1)).
  std::array<float, 8> textureCoordinates{0, 0, 1, 0, 0, 1, 1, 1};
  Color color{1.0f};    ///< the Color attribute (used when there is no "Cs")
  Color opacity{1.0f};  ///< the Opacity attribute (used when there is no "Os")
  std::string name;     ///< Attribute "identifier" "name", or "": names the primitive in diagnostics
  /// The projection is orthographic: the view direction is (0, 0, 1)
  /// everywhere (else it runs from the eye at the origin to the point).
  /// Camera-facing curves and points need it.
  bool orthographic = false;
  /// TrimCurve in force (checked by the graphics state), or null: trims NuPatch.
  std::shared_ptr<const reyes::TrimCurves> trimCurves;
  /// Attribute "trimcurve" "sense": true for "inside" (the default, the inside of the loops is kept).
  bool trimKeepsInside = true;
  /// Points keep the request's order instead of sorting along the screen
  /// (deformation blur: every motion key's chunks must hold the same points).
  bool keepPointOrder = false;

  PrimitiveSetup();
};

/// Direction of a split.
enum class SplitDirection { U, V, Auto };

/// A primitive in camera space.
class Primitive {
 public:
  virtual ~Primitive() = default;
  /// A box holding every point of the primitive, in camera space.
  virtual Bound3 Bound() const = 0;
  /// False for aggregates (polygon meshes) that must be split before dicing.
  virtual bool Diceable() const { return true; }
  /// Appends smaller pieces that together make this primitive. Parametric
  /// surfaces halve their parameter range in `direction` (Auto: the longer
  /// side in camera space); aggregates split into their parts.
  virtual void Split(SplitDirection direction, std::vector<std::unique_ptr<Primitive>>& out) const = 0;
  /// Evaluates an nu x nv grid (nu, nv >= 1) of the fields in `wanted`.
  virtual void Dice(int nu, int nv, const GridFields& wanted, Grid& out) const = 0;
  /// Micropolygons across u however large the piece is on screen (a curve
  /// piece: 1, a strip along v); 0 when the pipeline measures the rate.
  virtual int FixedRateU() const { return 0; }
  /// Aggregates only: true when the parts must share one dice density (mesh
  /// faces share edges); false when each part is measured on its own
  /// (separate curves).
  virtual bool PartsShareDensity() const { return true; }
  /// True, with the grid's size, for a piece that dices at a size of its own
  /// and is never measured or split further (a chunk of points: one vertex
  /// per point, Dice ignores the rates it is given).
  virtual bool FixedDice(int* nu, int* nv) const {
    (void)nu;
    (void)nv;
    return false;
  }
};

/// Makes the primitive of a geometric request (Sphere, Patch, PointsPolygons,
/// ...). Reports bad or unused parameters to `sink`; returns null for a
/// request that makes no geometry (or that is not supported yet).
std::unique_ptr<Primitive> CreatePrimitive(const rib::Request& request, const PrimitiveSetup& setup,
                                           rib::DiagnosticSink& sink);
/// True when CreatePrimitive makes a primitive of requests of this kind;
/// the graphics state reports the other geometric requests as not rendered.
bool MakesPrimitive(rib::RequestId id);

}  // namespace primitives

#pragma once
// Primitive variables: reading them from a request's parameter list and
// interpolating them onto grid vertices.
//
// Every family describes, for each grid vertex, a VertexStencil: which items
// of each storage class it reads and with which weights. One routine then
// interpolates any variable of any class through it:
//   constant     item 0
//   uniform      item uniformIndex (the face or patch)
//   varying      bilinear over the four corner items varying[]
//   facevarying  bilinear over the four corner items faceVarying[]
//   vertex       through the patch basis (cubic: 16 items and weights; a
//                weighted sum of up to kMaxStencilItems items, as subdivision
//                patches give), otherwise like varying (bilinear patches,
//                quadrics, polygons)
//   facevarying  or a weighted sum of items (subdivision facevarying patches)
// Values are kept in object space; point, vector and normal variables are
// transformed to camera space after interpolation.

#include <memory>
#include <string>
#include <vector>

#include "primitives/primitive.h"
#include "rib/counts.h"
#include "rib/request.h"

namespace primitives {

/// One primitive variable of a request, values in object space.
struct PrimVar {
  std::string name;
  rib::Declaration decl;
  std::vector<float> values;
  std::vector<std::string> strings;

  /// Floats per item.
  int Components() const { return decl.ValuesPerItem(); }
};

/// The primitive variables of one primitive.
struct PrimVarSet {
  std::vector<PrimVar> vars;  ///< user variables (reach the grid by name)
  /// The standard ones, or -1: indices into `standard`.
  int st = -1, s = -1, t = -1, Cs = -1, Os = -1, N = -1;
  std::vector<PrimVar> standard;  ///< st, s, t, Cs, Os, N as given

  /// The standard variable at index i, or null when i < 0.
  const PrimVar* Standard(int i) const { return i < 0 ? nullptr : &standard[i]; }
};

/// The most items a weighted stencil reads (a Gregory patch has 20 points).
inline constexpr int kMaxStencilItems = 20;

/// How one grid vertex reads each storage class (see file comment).
struct VertexStencil {
  int uniformIndex = 0;
  int varying[4] = {0, 0, 0, 0};      ///< items at corners (0,0) (1,0) (0,1) (1,1)
  int faceVarying[4] = {0, 0, 0, 0};  ///< facevarying items at the same corners
  double s = 0.0, t = 0.0;            ///< position in the corner quad, 0..1
  bool cubic = false;                 ///< vertex class through the basis
  int vertex[16] = {};                ///< cubic: items, u fastest
  double wu[4] = {}, wv[4] = {};      ///< cubic: basis weights
  /// More than 0: the vertex class is the weighted sum of these items (before `cubic`).
  int vertexCount = 0;
  int vertexItems[kMaxStencilItems];
  double vertexWeights[kMaxStencilItems];
  /// More than 0: the facevarying class is the weighted sum of these items.
  int faceVaryingCount = 0;
  int faceVaryingItems[kMaxStencilItems];
  double faceVaryingWeights[kMaxStencilItems];
};

/// Reads the parameter list of `request` into `out`. Position parameters
/// (P, Pw, Pz) are skipped; `takesPositions` false reports them as unused.
/// Checks value counts against `counts` (a bad parameter is reported and
/// dropped) and the types of the standard names.
void ReadPrimVars(const rib::Request& request, const rib::StorageCounts& counts,
                  bool takesPositions, PrimVarSet* out, rib::DiagnosticSink& sink);

/// Interpolates `var` at the n stencils into out (components planes of n
/// floats, or `components` floats when the result is the same for every
/// vertex; *uniform says which). Values stay in object space.
void InterpolatePrimVar(const PrimVar& var, const VertexStencil* stencils, size_t n,
                        std::vector<float>* out, bool* uniform);

/// Fills the Cs, Os, s, t, N (from a user "N") and named variables of `grid`
/// that `wanted` asks for. `defaultST` holds the default s and t planes
/// (2 planes of n floats) used when the request gives no st/s/t.
void FillPrimVars(const PrimVarSet& vars, const PrimitiveSetup& setup, const Matrix4& normalMatrix,
                  const VertexStencil* stencils, const std::vector<double>& defaultS,
                  const std::vector<double>& defaultT, const GridFields& wanted, Grid& grid);

/// The widths of curves and points: "width" (one per item of its storage
/// class) or "constantwidth", default 1; object-space lengths.
struct Widths {
  std::vector<float> values;  ///< "width", empty when not given
  rib::StorageClass storage = rib::StorageClass::Varying;  ///< of "width"
  float constant = 1.0f;      ///< "constantwidth", or 1
};

/// Moves "width" and "constantwidth" out of vars.vars into *out. False (an
/// error reported at the request) when a width is negative, not finite or
/// beyond 1e30.
bool TakeWidths(const rib::Request& request, PrimVarSet* vars, Widths* out, rib::DiagnosticSink& sink);

/// The factor that turns an object-space length into a camera-space one:
/// the cube root of the transform's determinant (exact for uniform scaling).
double LengthScale(const Matrix4& cameraFromObject);

/// False (an error reported at the request) when a position of P is not
/// finite or beyond 1e30 in magnitude; *p then names the first one.
bool PositionsUsable(const rib::Request& request, const rib::Parameter* p, rib::DiagnosticSink& sink);
/// The counts of each storage class of a Curves or Points request and its
/// "P" (counts->vertex points, each usable); null after a located error
/// that starts with `what` ("Curves", "Points").
const rib::Parameter* CountedPositions(const rib::Request& request, const PrimitiveSetup& setup, const char* what,
                                       rib::StorageCounts* counts, rib::DiagnosticSink& sink);

}  // namespace primitives

#pragma once
// A diced grid: (nu+1) x (nv+1) vertices in camera space, u varying fastest,
// stored as structure-of-arrays float planes. A 3-component field holds three
// contiguous planes (all x, then all y, then all z), so the shading VM can
// run over each plane as one array. Only the fields the pipeline asked for
// are filled; `present` says which.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "reyes/core/sample_mask.h"
#include "reyes/core/vec.h"

namespace reyes {

/// One standard field of a grid, as a bit of a GridFields mask.
enum class GridField : uint32_t {
  P = 1u << 0,      ///< position (3 planes)
  N = 1u << 1,      ///< shading normal (3 planes): Ng, or an interpolated "N"
  Ng = 1u << 2,     ///< geometric normal dPdu ^ dPdv, oriented (3 planes)
  dPdu = 1u << 3,   ///< derivative of P along u (3 planes)
  dPdv = 1u << 4,   ///< derivative of P along v (3 planes)
  u = 1u << 5,      ///< surface parameter u
  v = 1u << 6,      ///< surface parameter v
  du = 1u << 7,     ///< parameter step to the next vertex along u
  dv = 1u << 8,     ///< parameter step to the next vertex along v
  s = 1u << 9,      ///< texture coordinate s
  t = 1u << 10,     ///< texture coordinate t
  Cs = 1u << 11,    ///< surface colour (3 planes)
  Os = 1u << 12,    ///< surface opacity (3 planes)
  Variables = 1u << 13,  ///< named primitive variables (see GridFields::variables)
};

/// Which fields a dicer should fill.
struct GridFields {
  uint32_t bits = 0;
  /// With the Variables bit: the names wanted; empty means every variable.
  std::vector<std::string> variables;

  GridFields() = default;
  /// From a raw bit mask.
  explicit GridFields(uint32_t mask) : bits(mask) {}
  /// One field.
  GridFields(GridField f) : bits(static_cast<uint32_t>(f)) {}  // NOLINT: implicit by design
  /// Every standard field and every named variable.
  static GridFields All() { return GridFields((1u << 14) - 1); }

  /// Adds a field.
  GridFields& Add(GridField f) {
    bits |= static_cast<uint32_t>(f);
    return *this;
  }
  /// True when the field is wanted.
  bool Has(GridField f) const { return (bits & static_cast<uint32_t>(f)) != 0; }
  /// True when the named primitive variable is wanted.
  bool WantsVariable(std::string_view name) const {
    if (!Has(GridField::Variables)) return false;
    if (variables.empty()) return true;
    for (const std::string& n : variables)
      if (n == name) return true;
    return false;
  }
};

/// Combines two fields into a mask.
inline GridFields operator|(GridField a, GridField b) {
  return GridFields(static_cast<uint32_t>(a) | static_cast<uint32_t>(b));
}
/// Adds a field to a mask.
inline GridFields operator|(GridFields a, GridField b) { return a.Add(b); }

/// The value type of a named grid variable (its RI declaration type).
enum class GridValueType : uint8_t { Float, Integer, String, Point, Vector, Normal, Color, HPoint, Matrix };

/// A named primitive variable on a grid, interpolated to the vertices (or one
/// value for the whole grid when `uniform`). Point, vector and normal values
/// are in camera space.
struct GridVariable {
  std::string name;          ///< the name the pipeline binds to a shader parameter
  std::string declaration;   ///< the RI declaration it came from, e.g. "varying color"
  GridValueType type = GridValueType::Float;
  int arraySize = 1;         ///< n for "type[n]"
  int components = 1;        ///< floats per vertex: components of the type * arraySize
  bool uniform = false;      ///< one value for the grid (constant/uniform class)
  /// Uniform: `components` floats. Varying: `components` planes of VertexCount() floats.
  std::vector<float> data;
  std::vector<std::string> strings;  ///< string values (always uniform)

  /// The first float of component c (a plane when varying).
  float* Plane(int c, int vertexCount) { return data.data() + static_cast<size_t>(c) * (uniform ? 1 : vertexCount); }
  /// The first float of component c (a plane when varying).
  const float* Plane(int c, int vertexCount) const {
    return data.data() + static_cast<size_t>(c) * (uniform ? 1 : vertexCount);
  }
};

/// A grid of (nu+1) x (nv+1) vertices, vertex (i, j) at index j*(nu+1) + i.
class Grid {
 public:
  int nu = 0;  ///< micropolygons along u
  int nv = 0;  ///< micropolygons along v
  uint32_t present = 0;  ///< GridField bits of the fields filled in

  std::vector<float> P, N, Ng, dPdu, dPdv;  ///< 3 planes each
  std::vector<float> u, v, du, dv, s, t;    ///< 1 plane each
  std::vector<float> Cs, Os;                ///< 3 planes each
  std::vector<GridVariable> variables;      ///< named primitive variables
  /// A grid of points (Points): every vertex is a camera-facing disk of
  /// diameter width[k] (camera space), nv is 0 and nu + 1 the point count;
  /// there are no micropolygons between the vertices.
  bool points = false;
  std::vector<float> width;  ///< points only: one plane, camera-space diameters
  /// Null, or the per-sample test of a trimmed surface: the hider keeps a
  /// covered sample only where mask->Keeps(u, v) at the sample (the dicer
  /// then fills the u and v planes).
  std::shared_ptr<const SampleMask> mask;

  /// Vertices per row (along u).
  int RowLength() const { return nu + 1; }
  /// Number of vertices.
  int VertexCount() const { return (nu + 1) * (nv + 1); }
  /// Index of vertex (i, j).
  int Index(int i, int j) const { return j * (nu + 1) + i; }
  /// True when the field was filled.
  bool Has(GridField f) const { return (present & static_cast<uint32_t>(f)) != 0; }

  /// Sizes the grid for nu x nv micropolygons and allocates exactly the
  /// standard fields of `fields` (other planes are emptied); clears variables.
  void Reset(int nuCount, int nvCount, uint32_t fields) {
    nu = nuCount;
    nv = nvCount;
    present = fields & ~static_cast<uint32_t>(GridField::Variables);
    size_t n = static_cast<size_t>(VertexCount());
    auto size = [&](std::vector<float>& plane, GridField f, size_t planes) {
      if (fields & static_cast<uint32_t>(f)) plane.assign(n * planes, 0.0f);
      else plane.clear();
    };
    size(P, GridField::P, 3);
    size(N, GridField::N, 3);
    size(Ng, GridField::Ng, 3);
    size(dPdu, GridField::dPdu, 3);
    size(dPdv, GridField::dPdv, 3);
    size(u, GridField::u, 1);
    size(v, GridField::v, 1);
    size(du, GridField::du, 1);
    size(dv, GridField::dv, 1);
    size(s, GridField::s, 1);
    size(t, GridField::t, 1);
    size(Cs, GridField::Cs, 3);
    size(Os, GridField::Os, 3);
    variables.clear();
    points = false;
    width.clear();
    mask.reset();
  }

  /// Reads vertex i of a 3-plane field.
  Vec3f Get3(const std::vector<float>& field, int i) const {
    size_t n = static_cast<size_t>(VertexCount());
    return Vec3f(field[i], field[n + i], field[2 * n + i]);
  }
  /// Writes vertex i of a 3-plane field.
  void Set3(std::vector<float>& field, int i, const Vec3f& value) const {
    size_t n = static_cast<size_t>(VertexCount());
    field[i] = value.x;
    field[n + i] = value.y;
    field[2 * n + i] = value.z;
  }
  /// Finds a named variable, or nullptr.
  const GridVariable* FindVariable(std::string_view name) const {
    for (const GridVariable& var : variables)
      if (var.name == name) return &var;
    return nullptr;
  }
};

}  // namespace reyes

#include "primitives/primvars.h"

#include <cmath>
#include <cstdio>
#include <string_view>

namespace primitives {
namespace {

using reyes::GridValueType;
using reyes::GridVariable;
using rib::DataType;
using rib::StorageClass;

bool IsPosition(std::string_view name) { return name == "P" || name == "Pw" || name == "Pz"; }

// The declaration a standard variable must have, or "" for a user variable.
bool StandardTypeOk(const rib::Parameter& p, bool* isStandard) {
  *isStandard = true;
  const rib::Declaration& d = p.decl;
  if (p.name == "st") return d.type == DataType::Float && d.arraySize == 2;
  if (p.name == "s" || p.name == "t") return d.type == DataType::Float && d.arraySize == 1;
  if (p.name == "Cs" || p.name == "Os")
    return d.type == DataType::Color && d.arraySize == 1 && d.ValuesPerItem() == 3;
  if (p.name == "N") return d.type == DataType::Normal && d.arraySize == 1;
  *isStandard = false;
  return true;
}

GridValueType ValueType(DataType type) {
  switch (type) {
    case DataType::Float: return GridValueType::Float;
    case DataType::Integer: return GridValueType::Integer;
    case DataType::String: return GridValueType::String;
    case DataType::Point: return GridValueType::Point;
    case DataType::Vector: return GridValueType::Vector;
    case DataType::Normal: return GridValueType::Normal;
    case DataType::Color: return GridValueType::Color;
    case DataType::HPoint: return GridValueType::HPoint;
    case DataType::Matrix: return GridValueType::Matrix;
  }
  return GridValueType::Float;
}

// The value of component c of item `item`.
inline double Item(const PrimVar& var, int components, int item, int c) {
  return var.values[static_cast<size_t>(item) * components + c];
}

// Bilinear blend of four corner items in the form (1-t)*a + t*b.
inline double Bilinear(const PrimVar& var, int components, const int corners[4], double s,
                       double t, int c) {
  double bottom = (1.0 - s) * Item(var, components, corners[0], c) +
                  s * Item(var, components, corners[1], c);
  double top = (1.0 - s) * Item(var, components, corners[2], c) +
               s * Item(var, components, corners[3], c);
  return (1.0 - t) * bottom + t * top;
}

// Transforms the 3-vectors of a point/vector/normal variable to camera space.
void ToCamera(DataType type, int arraySize, const Matrix4& cameraFromObject,
              const Matrix4& normalMatrix, std::vector<float>* planes, size_t n) {
  if (type != DataType::Point && type != DataType::Vector && type != DataType::Normal) return;
  for (int e = 0; e < arraySize; ++e) {
    float* x = planes->data() + static_cast<size_t>(3 * e) * n;
    float* y = x + n;
    float* z = y + n;
    for (size_t i = 0; i < n; ++i) {
      Vec3 p(x[i], y[i], z[i]);
      if (type == DataType::Point) p = cameraFromObject.TransformPoint(p);
      else if (type == DataType::Vector) p = cameraFromObject.TransformVector(p);
      else p = normalMatrix.TransformVector(p);
      x[i] = static_cast<float>(p.x);
      y[i] = static_cast<float>(p.y);
      z[i] = static_cast<float>(p.z);
    }
  }
}

// Interpolates into planes of n floats (broadcasting a uniform result).
std::vector<float> Planes(const PrimVar& var, const VertexStencil* stencils, size_t n) {
  std::vector<float> values;
  bool uniform = false;
  InterpolatePrimVar(var, stencils, n, &values, &uniform);
  if (!uniform) return values;
  int components = var.Components();
  std::vector<float> planes(static_cast<size_t>(components) * n);
  for (int c = 0; c < components; ++c)
    for (size_t i = 0; i < n; ++i) planes[c * n + i] = values[c];
  return planes;
}

}  // namespace

void ReadPrimVars(const rib::Request& request, const rib::StorageCounts& counts,
                  bool takesPositions, PrimVarSet* out, rib::DiagnosticSink& sink) {
  *out = PrimVarSet{};
  std::string requestName(rib::RequestName(request.id));
  for (const rib::Parameter& p : request.params) {
    if (IsPosition(p.name)) {
      if (!takesPositions)
        sink.Warning(request.loc, requestName + ": parameter '" + p.name + "' is not used");
      continue;
    }
    int64_t expected = counts.For(p.decl.storage) * p.decl.ValuesPerItem();
    if (static_cast<int64_t>(p.ValueCount()) != expected) {
      sink.Error(request.loc, requestName + ": parameter '" + p.name + "' (" + p.decl.ToString() +
                                  ") needs " + std::to_string(expected) + " values, got " +
                                  std::to_string(p.ValueCount()) + "; ignored");
      continue;
    }
    bool isString = p.decl.type == DataType::String;
    if (isString && p.decl.storage != StorageClass::Constant &&
        p.decl.storage != StorageClass::Uniform) {
      sink.Warning(request.loc, requestName + ": string parameter '" + p.name +
                                    "' must be constant or uniform; ignored");
      continue;
    }
    bool isStandard = false;
    if (!StandardTypeOk(p, &isStandard)) {
      sink.Warning(request.loc, requestName + ": parameter '" + p.name + "' declared as '" +
                                    p.decl.ToString() + "' has the wrong type; ignored");
      continue;
    }
    PrimVar var;
    var.name = p.name;
    var.decl = p.decl;
    if (p.decl.type == DataType::Integer) var.values.assign(p.ints.begin(), p.ints.end());
    else var.values = p.floats;
    var.strings = p.strings;
    if (!isStandard) {
      out->vars.push_back(std::move(var));
      continue;
    }
    int index = static_cast<int>(out->standard.size());
    if (p.name == "st") out->st = index;
    else if (p.name == "s") out->s = index;
    else if (p.name == "t") out->t = index;
    else if (p.name == "Cs") out->Cs = index;
    else if (p.name == "Os") out->Os = index;
    else out->N = index;
    out->standard.push_back(std::move(var));
  }
}

void InterpolatePrimVar(const PrimVar& var, const VertexStencil* stencils, size_t n,
                        std::vector<float>* out, bool* uniform) {
  const int components = var.Components();
  StorageClass storage = var.decl.storage;
  if (storage == StorageClass::Uniform && n > 0) {
    bool same = true;
    for (size_t i = 1; i < n && same; ++i) same = stencils[i].uniformIndex == stencils[0].uniformIndex;
    if (same) {
      out->assign(var.values.begin() + static_cast<size_t>(stencils[0].uniformIndex) * components,
                  var.values.begin() + static_cast<size_t>(stencils[0].uniformIndex + 1) * components);
      *uniform = true;
      return;
    }
  }
  if (storage == StorageClass::Constant || n == 0) {
    out->assign(var.values.begin(), var.values.begin() + components);
    *uniform = true;
    return;
  }
  *uniform = false;
  out->assign(static_cast<size_t>(components) * n, 0.0f);
  for (size_t i = 0; i < n; ++i) {
    const VertexStencil& st = stencils[i];
    for (int c = 0; c < components; ++c) {
      double value = 0.0;
      switch (storage) {
        case StorageClass::Uniform: value = Item(var, components, st.uniformIndex, c); break;
        case StorageClass::Varying: value = Bilinear(var, components, st.varying, st.s, st.t, c); break;
        case StorageClass::FaceVarying:
        case StorageClass::FaceVertex:
          if (st.faceVaryingCount > 0) {
            for (int a = 0; a < st.faceVaryingCount; ++a)
              value += st.faceVaryingWeights[a] * Item(var, components, st.faceVaryingItems[a], c);
          } else {
            value = Bilinear(var, components, st.faceVarying, st.s, st.t, c);
          }
          break;
        case StorageClass::Vertex:
          if (st.vertexCount > 0) {
            for (int a = 0; a < st.vertexCount; ++a)
              value += st.vertexWeights[a] * Item(var, components, st.vertexItems[a], c);
          } else if (st.cubic) {
            for (int b = 0; b < 4; ++b) {
              double row = 0.0;
              for (int a = 0; a < 4; ++a) row += st.wu[a] * Item(var, components, st.vertex[b * 4 + a], c);
              value += st.wv[b] * row;
            }
          } else {
            value = Bilinear(var, components, st.varying, st.s, st.t, c);
          }
          break;
        case StorageClass::Constant: break;
      }
      (*out)[c * n + i] = static_cast<float>(value);
    }
  }
}

void FillPrimVars(const PrimVarSet& vars, const PrimitiveSetup& setup, const Matrix4& normalMatrix,
                  const VertexStencil* stencils, const std::vector<double>& defaultS,
                  const std::vector<double>& defaultT, const GridFields& wanted, Grid& grid) {
  const size_t n = static_cast<size_t>(grid.VertexCount());
  auto colour = [&](GridField field, int index, const Color& fallback, std::vector<float>& plane) {
    if (!wanted.Has(field)) return;
    if (const PrimVar* var = vars.Standard(index)) {
      plane = Planes(*var, stencils, n);
    } else {
      for (int c = 0; c < 3; ++c)
        for (size_t i = 0; i < n; ++i) plane[c * n + i] = fallback[c];
    }
  };
  colour(GridField::Cs, vars.Cs, setup.color, grid.Cs);
  colour(GridField::Os, vars.Os, setup.opacity, grid.Os);

  if (wanted.Has(GridField::s) || wanted.Has(GridField::t)) {
    std::vector<float> st, s, t;
    if (const PrimVar* var = vars.Standard(vars.st)) st = Planes(*var, stencils, n);
    if (const PrimVar* var = vars.Standard(vars.s)) s = Planes(*var, stencils, n);
    if (const PrimVar* var = vars.Standard(vars.t)) t = Planes(*var, stencils, n);
    for (size_t i = 0; i < n; ++i) {
      if (wanted.Has(GridField::s))
        grid.s[i] = !st.empty() ? st[i] : !s.empty() ? s[i] : static_cast<float>(defaultS[i]);
      if (wanted.Has(GridField::t))
        grid.t[i] = !st.empty() ? st[n + i] : !t.empty() ? t[i] : static_cast<float>(defaultT[i]);
    }
  }

  if (wanted.Has(GridField::N) && vars.N >= 0) {
    grid.N = Planes(*vars.Standard(vars.N), stencils, n);
    ToCamera(DataType::Normal, 1, setup.cameraFromObject, normalMatrix, &grid.N, n);
  }

  if (!wanted.Has(GridField::Variables)) return;
  grid.present |= static_cast<uint32_t>(GridField::Variables);
  for (const PrimVar& var : vars.vars) {
    if (!wanted.WantsVariable(var.name)) continue;
    GridVariable out;
    out.name = var.name;
    out.declaration = var.decl.ToString();
    out.type = ValueType(var.decl.type);
    out.arraySize = var.decl.arraySize;
    out.components = var.Components();
    if (var.decl.type == DataType::String) {
      out.uniform = true;
      size_t item = var.decl.storage == StorageClass::Uniform && n > 0
                        ? static_cast<size_t>(stencils[0].uniformIndex)
                        : 0;
      size_t per = static_cast<size_t>(var.decl.arraySize);
      for (size_t k = 0; k < per && item * per + k < var.strings.size(); ++k)
        out.strings.push_back(var.strings[item * per + k]);
    } else {
      InterpolatePrimVar(var, stencils, n, &out.data, &out.uniform);
      if (var.decl.ComponentsPerElement() == 3)
        ToCamera(var.decl.type, var.decl.arraySize, setup.cameraFromObject, normalMatrix, &out.data,
                 out.uniform ? 1 : n);
    }
    grid.variables.push_back(std::move(out));
  }
}

bool TakeWidths(const rib::Request& request, PrimVarSet* vars, Widths* out, rib::DiagnosticSink& sink) {
  *out = Widths{};
  const std::string name(rib::RequestName(request.id));
  bool ok = true;
  for (size_t i = vars->vars.size(); i-- > 0;) {
    PrimVar& var = vars->vars[i];
    const bool perItem = var.name == "width", constant = var.name == "constantwidth";
    if (!perItem && !constant) continue;
    if (var.decl.type != DataType::Float || var.Components() != 1 || var.values.empty()) {
      sink.Warning(request.loc, name + ": parameter '" + var.name + "' must be a float; ignored");
    } else {
      for (size_t k = 0; k < var.values.size() && ok; ++k) {
        const float w = var.values[k];
        if (!(w >= 0.0f && w <= 1e30f)) {
          char value[32];
          std::snprintf(value, sizeof value, "%g", double(w));
          sink.Error(request.loc, name + ": " + var.name + " value " + std::to_string(k) + " (" + value +
                                      ") is negative, not finite or beyond 1e30; not rendered");
          ok = false;
        }
      }
      if (perItem) {
        out->storage = var.decl.storage;
        out->values = var.values;
      } else {
        out->constant = var.values[0];
      }
    }
    vars->vars.erase(vars->vars.begin() + static_cast<std::ptrdiff_t>(i));
  }
  return ok;
}

double LengthScale(const Matrix4& cameraFromObject) {
  const Matrix4& m = cameraFromObject;
  const double det = m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) -
                     m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
                     m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
  const double s = std::cbrt(std::fabs(det));
  return std::isfinite(s) ? s : 0.0;
}

const rib::Parameter* CountedPositions(const rib::Request& request, const PrimitiveSetup& setup, const char* what,
                                       rib::StorageCounts* counts, rib::DiagnosticSink& sink) {
  std::string error;
  if (!rib::ComputeStorageCounts(request, setup.uStep, setup.vStep, counts, &error)) {
    sink.Error(request.loc, std::string(what) + ": " + error);
    return nullptr;
  }
  const rib::Parameter* position = request.Find("P");
  if (!position || position->floats.size() != static_cast<size_t>(counts->vertex) * 3) {
    sink.Error(request.loc, std::string(what) + ": needs " + std::to_string(counts->vertex) + " positions in P");
    return nullptr;
  }
  return PositionsUsable(request, position, sink) ? position : nullptr;
}

bool PositionsUsable(const rib::Request& request, const rib::Parameter* p, rib::DiagnosticSink& sink) {
  if (!p) return true;
  for (size_t k = 0; k < p->floats.size(); ++k) {
    const float x = p->floats[k];
    if (!(std::fabs(x) <= 1e30f)) {
      sink.Error(request.loc, std::string(rib::RequestName(request.id)) + ": " + p->name + " value " +
                                  std::to_string(k) + " is not finite or beyond 1e30; not rendered");
      return false;
    }
  }
  return true;
}

}  // namespace primitives

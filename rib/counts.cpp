#include "rib/counts.h"

#include <algorithm>

namespace rib {
namespace {

std::string Num(int64_t n) {
  return std::to_string(n);
}

// The position parameter fixes the vertex count of several primitives.
bool PositionCount(const Request& r, bool required, int64_t* count, std::string* error) {
  *count = -1;
  for (const Parameter& p : r.params) {
    int per = 0;
    if (p.name == "P")
      per = 3;
    else if (p.name == "Pw")
      per = 4;
    else if (p.name == "Pz")
      per = 1;
    if (per == 0) continue;
    if (p.decl.type == DataType::String || p.decl.type == DataType::Integer) {
      *error = "parameter '" + p.name + "' must be numeric";
      return false;
    }
    per = p.decl.ValuesPerItem();
    int64_t n = static_cast<int64_t>(p.floats.size());
    if (n % per != 0) {
      *error =
          "parameter '" + p.name + "' has " + Num(n) + " values, not a multiple of " + Num(per);
      return false;
    }
    if (*count >= 0 && *count != n / per) {
      *error = "parameters P, Pw and Pz disagree on the vertex count";
      return false;
    }
    *count = n / per;
  }
  if (*count < 0 && required) {
    *error = "needs a position parameter P (or Pw)";
    return false;
  }
  return true;
}

bool Sum(const std::vector<int>& values, int minimum, const char* what, int64_t* sum,
         std::string* error) {
  *sum = 0;
  for (int v : values) {
    if (v < minimum) {
      *error = std::string(what) + " has an entry " + Num(v) + " below " + Num(minimum);
      return false;
    }
    *sum += v;
  }
  return true;
}

// Checks indices against the vertex count; sets it from max+1 when unknown.
bool CheckIndices(const std::vector<int>& verts, int64_t* vertices, std::string* error) {
  int64_t maxIndex = -1;
  for (int v : verts) {
    if (v < 0) {
      *error = "negative vertex index " + Num(v);
      return false;
    }
    maxIndex = std::max<int64_t>(maxIndex, v);
  }
  if (*vertices < 0) {
    *vertices = maxIndex + 1;
  } else if (maxIndex >= *vertices) {
    *error = "vertex index " + Num(maxIndex) + " out of range (" + Num(*vertices) + " vertices)";
    return false;
  }
  return true;
}

enum class Wrap { Periodic, NonPeriodic, Bad };
Wrap ParseWrap(const std::string& s) {
  if (s == "periodic") return Wrap::Periodic;
  if (s == "nonperiodic") return Wrap::NonPeriodic;
  return Wrap::Bad;
}

// Patches and varying items along one direction of a patch mesh or curve.
bool Segments(bool cubic, Wrap wrap, int64_t n, int step, const char* what, int64_t* patches,
              int64_t* varyings, std::string* error) {
  if (!cubic) {
    int64_t minimum = wrap == Wrap::Periodic ? 1 : 2;
    if (n < minimum) {
      *error =
          std::string(what) + " " + Num(n) + " is too small (needs at least " + Num(minimum) + ")";
      return false;
    }
    *patches = wrap == Wrap::Periodic ? n : n - 1;
  } else {
    if (step <= 0) {
      *error = "bad basis step " + Num(step);
      return false;
    }
    if (wrap == Wrap::Periodic) {
      if (n < step || n % step != 0) {
        *error =
            std::string(what) + " " + Num(n) + " is not a multiple of the basis step " + Num(step);
        return false;
      }
      *patches = n / step;
    } else {
      if (n < 4 || (n - 4) % step != 0) {
        *error = std::string(what) + " " + Num(n) + " does not fit the basis step " + Num(step) +
                 " (needs 4 + k*" + Num(step) + ")";
        return false;
      }
      *patches = (n - 4) / step + 1;
    }
  }
  *varyings = wrap == Wrap::Periodic ? *patches : *patches + 1;
  return true;
}

bool CubicType(const std::string& type, bool* cubic, std::string* error) {
  if (type == "bilinear")
    *cubic = false;
  else if (type == "bicubic")
    *cubic = true;
  else {
    *error = "unknown type '" + type + "'";
    return false;
  }
  return true;
}

}  // namespace

int64_t StorageCounts::For(StorageClass storage) const {
  switch (storage) {
    case StorageClass::Constant:
      return 1;
    case StorageClass::Uniform:
      return uniform;
    case StorageClass::Varying:
      return varying;
    case StorageClass::Vertex:
      return vertex;
    case StorageClass::FaceVarying:
    case StorageClass::FaceVertex:
      return faceVarying;
  }
  return 1;
}

bool IsGeometric(RequestId id) {
  switch (id) {
    case RequestId::Polygon:
    case RequestId::GeneralPolygon:
    case RequestId::PointsPolygons:
    case RequestId::PointsGeneralPolygons:
    case RequestId::Patch:
    case RequestId::PatchMesh:
    case RequestId::NuPatch:
    case RequestId::SubdivisionMesh:
    case RequestId::HierarchicalSubdivisionMesh:
    case RequestId::Sphere:
    case RequestId::Cone:
    case RequestId::Cylinder:
    case RequestId::Hyperboloid:
    case RequestId::Paraboloid:
    case RequestId::Disk:
    case RequestId::Torus:
    case RequestId::Points:
    case RequestId::Curves:
    case RequestId::Blobby:
      return true;
    default:
      return false;
  }
}

bool ComputeStorageCounts(const Request& r, int uStep, int vStep, StorageCounts* c,
                          std::string* error) {
  *c = StorageCounts{};
  int64_t positions = -1;
  switch (r.id) {
    case RequestId::Polygon:
    case RequestId::Points: {
      if (!PositionCount(r, true, &positions, error)) return false;
      c->varying = c->vertex = c->faceVarying = positions;
      return true;
    }
    case RequestId::GeneralPolygon: {
      if (!PositionCount(r, true, &positions, error)) return false;
      int64_t total = 0;
      if (!Sum(r.args[0].ints, 1, "nvertices", &total, error)) return false;
      if (total != positions) {
        *error = "nvertices sums to " + Num(total) + " but P has " + Num(positions) + " points";
        return false;
      }
      c->varying = c->vertex = c->faceVarying = positions;
      return true;
    }
    case RequestId::PointsPolygons:
    case RequestId::SubdivisionMesh:
    case RequestId::HierarchicalSubdivisionMesh: {
      const bool subdivision = r.id != RequestId::PointsPolygons;
      const std::vector<int>& nverts = r.args[subdivision ? 1 : 0].ints;
      const std::vector<int>& verts = r.args[subdivision ? 2 : 1].ints;
      if (!PositionCount(r, true, &positions, error)) return false;
      int64_t total = 0;
      if (!Sum(nverts, 1, "nvertices", &total, error)) return false;
      if (total != static_cast<int64_t>(verts.size())) {
        *error = "nvertices sums to " + Num(total) + " but there are " + Num(verts.size()) +
                 " vertex indices";
        return false;
      }
      if (!CheckIndices(verts, &positions, error)) return false;
      if (subdivision && r.args.size() > 3) {
        const std::vector<std::string>& tags = r.args[3].strings;
        const std::vector<int>& nargs = r.args[4].ints;
        // PRMan's form adds stringargs after floatargs, and nargs then
        // holds three counts per tag (integers, floats, strings).
        const bool withStrings = r.args.size() > 7;
        const size_t stride = withStrings ? 3 : 2;
        if (nargs.size() != stride * tags.size()) {
          *error = "nargs has " + Num(nargs.size()) + " entries, expected " + Num(stride) + " per tag (" +
                   Num(stride * tags.size()) + ")";
          return false;
        }
        int64_t counts[3] = {0, 0, 0};
        for (size_t i = 0; i < nargs.size(); ++i) {
          if (nargs[i] < 0) {
            *error = "negative entry in nargs";
            return false;
          }
          counts[i % stride] += nargs[i];
        }
        if (counts[0] != static_cast<int64_t>(r.args[5].ints.size()) ||
            counts[1] != static_cast<int64_t>(r.args[6].floats.size()) ||
            (withStrings && counts[2] != static_cast<int64_t>(r.args[7].strings.size()))) {
          *error = "tag arguments do not match nargs (" + Num(counts[0]) + " integers" +
                   (withStrings ? ", " + Num(counts[1]) + " floats and " + Num(counts[2]) + " strings"
                                : " and " + Num(counts[1]) + " floats") +
                   " expected)";
          return false;
        }
      }
      c->uniform = static_cast<int64_t>(nverts.size());
      c->varying = c->vertex = positions;
      c->faceVarying = static_cast<int64_t>(verts.size());
      return true;
    }
    case RequestId::PointsGeneralPolygons: {
      const std::vector<int>& nloops = r.args[0].ints;
      const std::vector<int>& nverts = r.args[1].ints;
      const std::vector<int>& verts = r.args[2].ints;
      if (!PositionCount(r, true, &positions, error)) return false;
      int64_t loops = 0, total = 0;
      if (!Sum(nloops, 1, "nloops", &loops, error)) return false;
      if (loops != static_cast<int64_t>(nverts.size())) {
        *error = "nloops sums to " + Num(loops) + " but nvertices has " + Num(nverts.size()) +
                 " entries";
        return false;
      }
      if (!Sum(nverts, 1, "nvertices", &total, error)) return false;
      if (total != static_cast<int64_t>(verts.size())) {
        *error = "nvertices sums to " + Num(total) + " but there are " + Num(verts.size()) +
                 " vertex indices";
        return false;
      }
      if (!CheckIndices(verts, &positions, error)) return false;
      c->uniform = static_cast<int64_t>(nloops.size());
      c->varying = c->vertex = positions;
      c->faceVarying = static_cast<int64_t>(verts.size());
      return true;
    }
    case RequestId::Patch: {
      bool cubic = false;
      if (!CubicType(r.S(0), &cubic, error)) return false;
      c->varying = c->faceVarying = 4;
      c->vertex = cubic ? 16 : 4;
      return true;
    }
    case RequestId::PatchMesh: {
      bool cubic = false;
      if (!CubicType(r.S(0), &cubic, error)) return false;
      Wrap uwrap = ParseWrap(r.S(2)), vwrap = ParseWrap(r.S(4));
      if (uwrap == Wrap::Bad || vwrap == Wrap::Bad) {
        *error = "wrap mode must be \"periodic\" or \"nonperiodic\"";
        return false;
      }
      int64_t nu = r.I(1), nv = r.I(3), nup = 0, nvp = 0, nuv = 0, nvv = 0;
      if (!Segments(cubic, uwrap, nu, uStep, "nu", &nup, &nuv, error)) return false;
      if (!Segments(cubic, vwrap, nv, vStep, "nv", &nvp, &nvv, error)) return false;
      c->uniform = nup * nvp;
      c->varying = nuv * nvv;
      c->vertex = nu * nv;
      c->faceVarying = 4 * nup * nvp;
      return true;
    }
    case RequestId::NuPatch: {
      int64_t nu = r.I(0), uorder = r.I(1), nv = r.I(5), vorder = r.I(6);
      const std::vector<float>& uknot = r.args[2].floats;
      const std::vector<float>& vknot = r.args[7].floats;
      if (uorder < 1 || vorder < 1 || nu < uorder || nv < vorder) {
        *error = "needs order >= 1 and at least order control points in each direction";
        return false;
      }
      if (static_cast<int64_t>(uknot.size()) != nu + uorder ||
          static_cast<int64_t>(vknot.size()) != nv + vorder) {
        *error = "knot vectors need nu+uorder (" + Num(nu + uorder) + ") and nv+vorder (" +
                 Num(nv + vorder) + ") values, got " + Num(uknot.size()) + " and " +
                 Num(vknot.size());
        return false;
      }
      for (const std::vector<float>* knots : {&uknot, &vknot})
        for (size_t i = 1; i < knots->size(); ++i)
          if (!((*knots)[i] >= (*knots)[i - 1])) {
            *error = "knot vector is decreasing";
            return false;
          }
      int64_t useg = nu - uorder + 1, vseg = nv - vorder + 1;
      c->uniform = useg * vseg;
      c->varying = (useg + 1) * (vseg + 1);
      c->vertex = nu * nv;
      c->faceVarying = c->varying;
      return true;
    }
    case RequestId::Sphere:
    case RequestId::Cone:
    case RequestId::Cylinder:
    case RequestId::Hyperboloid:
    case RequestId::Paraboloid:
    case RequestId::Disk:
    case RequestId::Torus: {
      c->varying = c->vertex = c->faceVarying = 4;
      return true;
    }
    case RequestId::Curves: {
      bool cubic = false;
      const std::string& type = r.S(0);
      if (type != "linear" && type != "cubic") {
        *error = "type must be \"linear\" or \"cubic\", not '" + type + "'";
        return false;
      }
      cubic = type == "cubic";
      Wrap wrap = ParseWrap(r.S(2));
      if (wrap == Wrap::Bad) {
        *error = "wrap mode must be \"periodic\" or \"nonperiodic\"";
        return false;
      }
      int64_t vertices = 0, varyings = 0;
      for (int n : r.args[1].ints) {
        int64_t segs = 0, vary = 0;
        if (!Segments(cubic, wrap, n, vStep, "nvertices", &segs, &vary, error)) return false;
        vertices += n;
        varyings += vary;
      }
      if (!PositionCount(r, true, &positions, error)) return false;
      if (positions != vertices) {
        *error = "nvertices sums to " + Num(vertices) + " but P has " + Num(positions) + " points";
        return false;
      }
      c->uniform = static_cast<int64_t>(r.args[1].ints.size());
      c->vertex = vertices;
      c->varying = c->faceVarying = varyings;
      return true;
    }
    case RequestId::Blobby: {
      int64_t leaves = r.I(0);
      if (leaves < 0) {
        *error = "negative leaf count";
        return false;
      }
      c->varying = c->vertex = c->faceVarying = leaves;
      return true;
    }
    default:
      return true;
  }
}

bool CheckValueCounts(const Request& r, int uStep, int vStep, std::string* error) {
  StorageCounts counts;
  bool geometric = IsGeometric(r.id);
  if (geometric && !ComputeStorageCounts(r, uStep, vStep, &counts, error)) {
    *error = std::string(RequestName(r.id)) + ": " + *error;
    return false;
  }
  for (const Parameter& p : r.params) {
    if (!p.declared) continue;  // its count is checked once the target has typed it
    int64_t items = geometric ? counts.For(p.decl.storage) : 1;
    int64_t expected = items * p.decl.ValuesPerItem();
    int64_t got = static_cast<int64_t>(p.ValueCount());
    if (got != expected) {
      *error = std::string(RequestName(r.id)) + ": parameter '" + p.name + "' (" +
               p.decl.ToString() + ") needs " + Num(expected) + " values, got " + Num(got);
      return false;
    }
  }
  return true;
}

}  // namespace rib

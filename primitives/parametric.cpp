#include "primitives/parametric.h"

#include <algorithm>
#include <cmath>

#include "glm/geometric.hpp"

namespace primitives {
namespace {

// True when dPdu ^ dPdv gives no reliable direction: a derivative vanishes
// (relative to the other) or the two are parallel.
bool Degenerate(const Vec3& dPdu, const Vec3& dPdv) {
  double lenU = glm::length(dPdu), lenV = glm::length(dPdv);
  if (!(lenU > 0.0) || !(lenV > 0.0)) return true;
  if (lenU <= 1e-9 * lenV || lenV <= 1e-9 * lenU) return true;
  return glm::length(glm::cross(dPdu, dPdv)) <= 1e-10 * lenU * lenV;
}

void Store(Grid& grid, std::vector<float>& plane, int i, const Vec3& value) {
  grid.Set3(plane, i, reyes::Vec3f(static_cast<float>(value.x), static_cast<float>(value.y),
                                   static_cast<float>(value.z)));
}

}  // namespace

void SurfaceShared::Init(const PrimitiveSetup& s, PrimVarSet v) {
  setup = s;
  normalMatrix = s.cameraFromObject.Inverse().Transposed();
  vars = std::move(v);
}

double ParametricSurface::SplitPoint(bool alongU) const {
  return alongU ? 0.5 * (range_.u0 + range_.u1) : 0.5 * (range_.v0 + range_.v1);
}

double ParametricSurface::InwardOffset(double x, bool alongU) const {
  return x <= 0.5 * (alongU ? DomainU() : DomainV()) ? DegenerateOffset() : -DegenerateOffset();
}

double ParametricSurface::DegenerateStart(double x, bool alongU) const {
  const double domain = alongU ? DomainU() : DomainV();
  return std::max(0.0, std::min(std::floor(x), domain - 1.0));
}

bool ParametricSurface::LongerInU() const {
  double us[9], vs[9];
  Vec3 P[9], dPdu[9], dPdv[9];
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      us[j * 3 + i] = range_.u0 + (range_.u1 - range_.u0) * 0.5 * i;
      vs[j * 3 + i] = range_.v0 + (range_.v1 - range_.v0) * 0.5 * j;
    }
  EvaluateGeometry(us, vs, 9, P, dPdu, dPdv);
  double longestU = 0.0, longestV = 0.0;
  for (int k = 0; k < 3; ++k) {
    longestU = std::max(longestU, glm::length(P[k * 3 + 1] - P[k * 3]) +
                                      glm::length(P[k * 3 + 2] - P[k * 3 + 1]));
    longestV = std::max(longestV, glm::length(P[3 + k] - P[k]) + glm::length(P[6 + k] - P[3 + k]));
  }
  return longestU >= longestV;
}

void ParametricSurface::Split(SplitDirection direction,
                              std::vector<std::unique_ptr<Primitive>>& out) const {
  bool alongU = direction == SplitDirection::U   ? true
                : direction == SplitDirection::V ? false
                                                 : AutoSplitAlongU();
  double cut = SplitPoint(alongU);
  ParamRange first = range_, second = range_;
  if (alongU) {
    first.u1 = cut;
    second.u0 = cut;
  } else {
    first.v1 = cut;
    second.v0 = cut;
  }
  out.push_back(WithRange(first));
  out.push_back(WithRange(second));
}

void ParametricSurface::Dice(int nu, int nv, const GridFields& wanted, Grid& out) const {
  nu = std::max(nu, 1);
  nv = std::max(nv, 1);
  out.Reset(nu, nv, wanted.bits);
  const SurfaceShared& shared = *shared_;
  const size_t n = static_cast<size_t>(out.VertexCount());
  const double domainU = DomainU(), domainV = DomainV();

  // Original parameters of every vertex: exactly u0 at i = 0 and u1 at i = nu.
  const bool lattice = lattice_ && lattice_->u.size() == static_cast<size_t>(nu) + 1 &&
                       lattice_->v.size() == static_cast<size_t>(nv) + 1;
  // Per-vertex scratch, kept per thread: a render dices thousands of grids
  // (and its plan thousands of test grids). Every element is written below
  // before it is read. A grid far larger than gridsize (a part spanning the
  // eye plane) gives its arrays back when done.
  thread_local std::vector<double> us, vs;
  thread_local std::vector<Vec3> P, dPdu, dPdv, normal;
  struct Release {
    ~Release() {
      if (us.capacity() <= 16384) return;
      us = {};
      vs = {};
      P = {};
      dPdu = {};
      dPdv = {};
      normal = {};
    }
  } release;
  us.resize(n);
  vs.resize(n);
  for (int j = 0; j <= nv; ++j) {
    double g = static_cast<double>(j) / nv;
    double v = lattice ? lattice_->v[static_cast<size_t>(j)] : (1.0 - g) * range_.v0 + g * range_.v1;
    for (int i = 0; i <= nu; ++i) {
      double f = static_cast<double>(i) / nu;
      size_t k = static_cast<size_t>(out.Index(i, j));
      us[k] = lattice ? lattice_->u[static_cast<size_t>(i)] : (1.0 - f) * range_.u0 + f * range_.u1;
      vs[k] = v;
    }
  }
  if (lattice && lattice_->edges) {
    // Boundary lines a seam moved (Lattice::edges): a row keeps its v, a
    // column its u; every evaluator below takes each vertex's own pair.
    for (int e = 0; e < 2; ++e) {
      const std::vector<double>& row = lattice_->edges->u[e];
      if (row.size() == static_cast<size_t>(nu) + 1)
        for (int i = 1; i < nu; ++i) us[static_cast<size_t>(out.Index(i, e ? nv : 0))] = row[static_cast<size_t>(i)];
      const std::vector<double>& column = lattice_->edges->v[e];
      if (column.size() == static_cast<size_t>(nv) + 1)
        for (int j = 1; j < nv; ++j)
          vs[static_cast<size_t>(out.Index(e ? nu : 0, j))] = column[static_cast<size_t>(j)];
    }
  }

  const bool userN = shared.vars.N >= 0;
  const bool wantNormal = wanted.Has(GridField::Ng) || (wanted.Has(GridField::N) && !userN);
  if (wantNormal || wanted.Has(GridField::P) || wanted.Has(GridField::dPdu) ||
      wanted.Has(GridField::dPdv)) {
    P.resize(n);
    dPdu.resize(n);
    dPdv.resize(n);
    EvaluateGeometry(us.data(), vs.data(), n, P.data(), dPdu.data(), dPdv.data());
    // Derivatives along the grid's u = param / DomainU().
    for (size_t k = 0; k < n; ++k) {
      dPdu[k] *= domainU;
      dPdv[k] *= domainV;
    }
    for (size_t k = 0; k < n; ++k) {
      int i = static_cast<int>(k);
      if (wanted.Has(GridField::P)) Store(out, out.P, i, P[k]);
      if (wanted.Has(GridField::dPdu)) Store(out, out.dPdu, i, dPdu[k]);
      if (wanted.Has(GridField::dPdv)) Store(out, out.dPdv, i, dPdv[k]);
    }
    if (wantNormal) {
      normal.resize(n);
      std::vector<size_t> degenerate;
      for (size_t k = 0; k < n; ++k) {
        normal[k] = glm::cross(dPdu[k], dPdv[k]);
        if (Degenerate(dPdu[k], dPdv[k])) degenerate.push_back(k);
      }
      if (!degenerate.empty()) {
        // Re-evaluate the derivatives a little inward (file comment of
        // parametric.h): once at the vertex's own parameter along the
        // degenerate direction, once at the start of its patch (0 for a
        // quadric) in that direction.
        size_t m = degenerate.size();
        std::vector<double> ou(2 * m), ov(2 * m);
        std::vector<Vec3> oP(2 * m), oU(2 * m), oV(2 * m);
        for (size_t d = 0; d < m; ++d) {
          size_t k = degenerate[d];
          ou[d] = ou[m + d] = us[k];
          ov[d] = ov[m + d] = vs[k];
          if (glm::length(dPdu[k]) < glm::length(dPdv[k])) {
            ov[d] = ov[m + d] = vs[k] + InwardOffset(vs[k], false);
            ou[m + d] = DegenerateStart(us[k], true);
          } else {
            ou[d] = ou[m + d] = us[k] + InwardOffset(us[k], true);
            ov[m + d] = DegenerateStart(vs[k], false);
          }
        }
        EvaluateGeometry(ou.data(), ov.data(), 2 * m, oP.data(), oU.data(), oV.data());
        for (size_t d = 0; d < m; ++d) {
          size_t k = degenerate[d];
          if (!Degenerate(oU[d], oV[d])) {
            normal[k] = glm::cross(oU[d], oV[d]) * (domainU * domainV);
            // Where the surface has one normal at that point (a sphere's
            // pole: both agree), every vertex there takes the patch-start
            // one, so that the vertices that are one point stay one point
            // when displaced. A cusp (a cone's apex) has no normal of its
            // own: each vertex keeps the normal of its side.
            if (!Degenerate(oU[m + d], oV[m + d])) {
              Vec3 common = glm::cross(oU[m + d], oV[m + d]) * (domainU * domainV);
              const double cosine = glm::dot(common, normal[k]) / (glm::length(common) * glm::length(normal[k]));
              if (cosine > 0.999) normal[k] = common;
            }
          } else if (FallbackNormal() != Vec3(0.0)) {
            normal[k] = FallbackNormal();
          }
        }
      }
      if (shared.setup.flipNormals)
        for (Vec3& nk : normal) nk = -nk;
      for (size_t k = 0; k < n; ++k) {
        int i = static_cast<int>(k);
        if (wanted.Has(GridField::Ng)) Store(out, out.Ng, i, normal[k]);
        if (wanted.Has(GridField::N) && !userN) Store(out, out.N, i, normal[k]);
      }
    }
  }

  // Parameters as the shaders see them.
  for (size_t k = 0; k < n; ++k) {
    if (wanted.Has(GridField::u)) out.u[k] = static_cast<float>(ShaderU(us[k]));
    if (wanted.Has(GridField::v)) out.v[k] = static_cast<float>(ShaderV(vs[k]));
    if (wanted.Has(GridField::du)) out.du[k] = static_cast<float>(ShaderStepU(nu));
    if (wanted.Has(GridField::dv)) out.dv[k] = static_cast<float>(ShaderStepV(nv));
  }

  const bool wantsVars = wanted.Has(GridField::s) || wanted.Has(GridField::t) ||
                         wanted.Has(GridField::Cs) || wanted.Has(GridField::Os) ||
                         (wanted.Has(GridField::N) && userN) || wanted.Has(GridField::Variables);
  if (!wantsVars) return;
  std::vector<VertexStencil> stencils;
  if (!shared.vars.vars.empty() || !shared.vars.standard.empty()) {
    stencils.resize(n);
    BuildStencils(us.data(), vs.data(), n, stencils.data());
  }
  std::vector<double> defaultS(n), defaultT(n);
  const std::array<float, 8>& tc = shared.setup.textureCoordinates;
  for (size_t k = 0; k < n; ++k) {
    double u = us[k] / domainU, v = vs[k] / domainV;
    if (UsesTextureCoordinates()) {
      defaultS[k] = (1.0 - v) * ((1.0 - u) * tc[0] + u * tc[2]) + v * ((1.0 - u) * tc[4] + u * tc[6]);
      defaultT[k] = (1.0 - v) * ((1.0 - u) * tc[1] + u * tc[3]) + v * ((1.0 - u) * tc[5] + u * tc[7]);
    } else {
      defaultS[k] = ShaderU(us[k]);
      defaultT[k] = ShaderV(vs[k]);
    }
  }
  FillPrimVars(shared.vars, shared.setup, shared.normalMatrix, stencils.data(), defaultS, defaultT,
               wanted, out);
}

Bound3 Padded(const Bound3& b) {
  double extent = std::max({std::abs(b.min.x), std::abs(b.min.y), std::abs(b.min.z),
                            std::abs(b.max.x), std::abs(b.max.y), std::abs(b.max.z)});
  Vec3 pad(1e-6 * extent + 1e-30);
  return Bound3(b.min - pad, b.max + pad);
}

void PartRange::Split(SplitDirection, std::vector<std::unique_ptr<Primitive>>& out) const {
  if (last_ - first_ > kLeafParts) {
    const size_t middle = first_ + (last_ - first_) / 2;
    out.push_back(WithParts(first_, middle));
    out.push_back(WithParts(middle, last_));
    return;
  }
  for (size_t i = first_; i < last_; ++i) AppendPart(i, out);
}

}  // namespace primitives

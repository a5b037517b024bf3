#include "primitives/trim.h"

#include <algorithm>
#include <cmath>

#include "primitives/nurbs_basis.h"

namespace primitives {
namespace {

using reyes::Vec4;

constexpr size_t kMaxPoints = size_t(1) << 20;
constexpr int kMaxHalvings = 12;
constexpr int kPiecesPerSpan = 8;

// One curve of a checked request, in double.
struct Curve {
  int order = 2, n = 2;
  std::vector<double> knots;
  std::vector<Vec4> control;  // (u, v, 0, w), homogeneous
  double lo = 0, hi = 1;      // [min, max] within the knot domain

  void Point(double x, double* u, double* v) const {
    const int p = order - 1;
    const int m = FindSpan(knots.data(), n, p, x);
    double N[kMaxNurbsOrder + 1];
    BasisFunctions(knots.data(), m, p, x, N, nullptr);
    Vec4 h(0.0);
    for (int r = 0; r <= p; ++r) h += N[r] * control[static_cast<size_t>(m - p + r)];
    *u = h.x / h.w;
    *v = h.y / h.w;
  }
};

// Curve c of the request (offsets into the arrays advance).
Curve ReadCurve(const reyes::TrimCurves& t, size_t c, size_t* knotAt, size_t* pointAt) {
  Curve curve;
  curve.order = t.order[c];
  curve.n = t.n[c];
  const size_t knots = static_cast<size_t>(curve.order) + static_cast<size_t>(curve.n);
  curve.knots.assign(t.knot.begin() + static_cast<std::ptrdiff_t>(*knotAt),
                     t.knot.begin() + static_cast<std::ptrdiff_t>(*knotAt + knots));
  for (size_t i = 0; i < static_cast<size_t>(curve.n); ++i) {
    const size_t k = *pointAt + i;
    curve.control.emplace_back(t.u[k], t.v[k], 0.0, t.w[k]);
  }
  const int p = curve.order - 1;
  const double first = curve.knots[static_cast<size_t>(p)], last = curve.knots[static_cast<size_t>(curve.n)];
  curve.lo = std::clamp(static_cast<double>(t.min[c]), first, last);
  curve.hi = std::clamp(static_cast<double>(t.max[c]), first, last);
  *knotAt += knots;
  *pointAt += static_cast<size_t>(curve.n);
  return curve;
}

std::string Where(size_t loop, size_t curve) {
  return "loop " + std::to_string(loop + 1) + ", curve " + std::to_string(curve + 1);
}

}  // namespace

bool TrimRegion::Check(const reyes::TrimCurves& t, std::string* error) {
  size_t curves = 0;
  for (size_t l = 0; l < t.curvesPerLoop.size(); ++l) {
    if (t.curvesPerLoop[l] < 1) {
      *error = "loop " + std::to_string(l + 1) + " has " + std::to_string(t.curvesPerLoop[l]) + " curves";
      return false;
    }
    curves += static_cast<size_t>(t.curvesPerLoop[l]);
  }
  if (t.order.size() != curves || t.n.size() != curves || t.min.size() != curves || t.max.size() != curves) {
    *error = "order, min, max and n need one value per curve (" + std::to_string(curves) + ")";
    return false;
  }
  size_t knots = 0, points = 0;
  for (size_t c = 0; c < curves; ++c) {
    if (t.order[c] < 2 || t.order[c] > kMaxNurbsOrder || t.n[c] < t.order[c]) {
      *error = "curve " + std::to_string(c + 1) + " needs 2 <= order <= " + std::to_string(kMaxNurbsOrder) +
               " and n >= order (order " + std::to_string(t.order[c]) + ", n " + std::to_string(t.n[c]) + ")";
      return false;
    }
    knots += static_cast<size_t>(t.order[c]) + static_cast<size_t>(t.n[c]);
    points += static_cast<size_t>(t.n[c]);
  }
  if (t.knot.size() != knots || t.u.size() != points || t.v.size() != points || t.w.size() != points) {
    *error = "needs " + std::to_string(knots) + " knots and " + std::to_string(points) +
             " values in each of u, v, w (got " + std::to_string(t.knot.size()) + ", " + std::to_string(t.u.size()) +
             ", " + std::to_string(t.v.size()) + ", " + std::to_string(t.w.size()) + ")";
    return false;
  }
  auto finite = [](const std::vector<float>& a) {
    return std::all_of(a.begin(), a.end(), [](float x) { return std::isfinite(x); });
  };
  if (!finite(t.knot) || !finite(t.min) || !finite(t.max) || !finite(t.u) || !finite(t.v) || !finite(t.w)) {
    *error = "knots, ranges and control points must be finite";
    return false;
  }
  for (float w : t.w)
    if (!(w > 0.0f)) {
      *error = "weights w must be positive";
      return false;
    }
  size_t knotAt = 0, pointAt = 0, c = 0;
  for (size_t l = 0; l < t.curvesPerLoop.size(); ++l) {
    double startU = 0, startV = 0, endU = 0, endV = 0;
    double lowU = INFINITY, lowV = INFINITY, highU = -INFINITY, highV = -INFINITY;
    for (int k = 0; k < t.curvesPerLoop[l]; ++k, ++c) {
      const float* kn = t.knot.data() + knotAt;
      const size_t nk = static_cast<size_t>(t.order[c]) + static_cast<size_t>(t.n[c]);
      for (size_t i = 1; i < nk; ++i)
        if (!(kn[i] >= kn[i - 1])) {
          *error = Where(l, static_cast<size_t>(k)) + ": knot vector is decreasing";
          return false;
        }
      const int p = t.order[c] - 1;
      if (!(kn[p] < kn[t.n[c]])) {
        *error = Where(l, static_cast<size_t>(k)) + ": empty knot domain";
        return false;
      }
      if (!(t.min[c] < t.max[c])) {
        *error = Where(l, static_cast<size_t>(k)) + ": needs min < max";
        return false;
      }
      Curve curve = ReadCurve(t, c, &knotAt, &pointAt);
      if (!(curve.lo < curve.hi)) {
        *error = Where(l, static_cast<size_t>(k)) + ": [min, max] lies outside the knot domain";
        return false;
      }
      for (const Vec4& h : curve.control) {
        lowU = std::min(lowU, h.x / h.w);
        highU = std::max(highU, h.x / h.w);
        lowV = std::min(lowV, h.y / h.w);
        highV = std::max(highV, h.y / h.w);
      }
      if (k == 0) curve.Point(curve.lo, &startU, &startV);
      curve.Point(curve.hi, &endU, &endV);
    }
    const double extent = std::max(highU - lowU, highV - lowV);
    const double gap = std::max(std::abs(endU - startU), std::abs(endV - startV));
    if (!(gap <= 1e-4 * extent + 1e-6)) {
      *error = "loop " + std::to_string(l + 1) + " is not closed: it ends at (" + std::to_string(endU) + ", " +
               std::to_string(endV) + "), not at its start (" + std::to_string(startU) + ", " +
               std::to_string(startV) + ")";
      return false;
    }
  }
  return true;
}

std::shared_ptr<const TrimRegion> TrimRegion::Build(const reyes::TrimCurves& t, bool keepInside,
                                                    double tolerance) {
  auto region = std::make_shared<TrimRegion>();
  region->keepInside_ = keepInside;
  size_t knotAt = 0, pointAt = 0, c = 0, total = 0;
  for (size_t l = 0; l < t.curvesPerLoop.size(); ++l) {
    std::vector<double> us, vs;
    for (int k = 0; k < t.curvesPerLoop[l]; ++k, ++c) {
      Curve curve = ReadCurve(t, c, &knotAt, &pointAt);
      // Span ends inside [lo, hi].
      std::vector<double> ends{curve.lo};
      for (double x : curve.knots)
        if (x > curve.lo && x < curve.hi && x != ends.back()) ends.push_back(x);
      ends.push_back(curve.hi);
      double pu, pv;
      curve.Point(curve.lo, &pu, &pv);
      if (us.empty()) {
        us.push_back(pu);
        vs.push_back(pv);
      }
      // Appends the points after (a, pa) up to (b, pb), halving while the
      // midpoint is off the chord.
      auto refine = [&](auto&& self, double a, double au, double av, double b, double bu, double bv,
                        int depth) -> void {
        const double m = 0.5 * (a + b);
        double mu, mv;
        curve.Point(m, &mu, &mv);
        const double cu = bu - au, cv = bv - av, len = std::hypot(cu, cv);
        const double off = len > 0 ? std::abs(cu * (mv - av) - cv * (mu - au)) / len : std::hypot(mu - au, mv - av);
        if (off > tolerance && depth < kMaxHalvings && total < kMaxPoints) {
          self(self, a, au, av, m, mu, mv, depth + 1);
          self(self, m, mu, mv, b, bu, bv, depth + 1);
          return;
        }
        us.push_back(bu);
        vs.push_back(bv);
        ++total;
      };
      for (size_t s = 0; s + 1 < ends.size(); ++s)
        for (int q = 0; q < kPiecesPerSpan; ++q) {
          const double a = ends[s] + (ends[s + 1] - ends[s]) * q / kPiecesPerSpan;
          const double b = q + 1 == kPiecesPerSpan ? ends[s + 1] : ends[s] + (ends[s + 1] - ends[s]) * (q + 1) / kPiecesPerSpan;
          double au, av, bu, bv;
          curve.Point(a, &au, &av);
          curve.Point(b, &bu, &bv);
          refine(refine, a, au, av, b, bu, bv, 0);
        }
    }
    // The loop closes from its last point to its first.
    for (size_t i = 0; i + 1 < us.size(); ++i)
      region->edges_.push_back({us[i], vs[i], us[i + 1], vs[i + 1]});
    if (us.size() > 1) region->edges_.push_back({us.back(), vs.back(), us.front(), vs.front()});
  }
  region->Index();
  return region;
}

void TrimRegion::Index() {
  lowU_ = lowV_ = INFINITY;
  highU_ = highV_ = -INFINITY;
  for (const Edge& e : edges_) {
    lowU_ = std::min({lowU_, e.u0, e.u1});
    highU_ = std::max({highU_, e.u0, e.u1});
    lowV_ = std::min({lowV_, e.v0, e.v1});
    highV_ = std::max({highV_, e.v0, e.v1});
  }
  bands_ = std::clamp(static_cast<int>(edges_.size() / 4), 1, 4096);
  bandHeight_ = highV_ > lowV_ ? (highV_ - lowV_) / bands_ : 1.0;
  std::vector<uint32_t> count(static_cast<size_t>(bands_) + 1, 0);
  auto bandsOf = [&](const Edge& e, int* b0, int* b1) {
    *b0 = Band(std::min(e.v0, e.v1));
    *b1 = Band(std::max(e.v0, e.v1));
  };
  for (const Edge& e : edges_) {
    int b0, b1;
    bandsOf(e, &b0, &b1);
    for (int b = b0; b <= b1; ++b) ++count[static_cast<size_t>(b)];
  }
  bandStart_.assign(static_cast<size_t>(bands_) + 1, 0);
  for (int b = 0; b < bands_; ++b) bandStart_[b + 1] = bandStart_[b] + count[b];
  bandEdges_.assign(bandStart_.back(), 0);
  std::vector<uint32_t> fill(bandStart_.begin(), bandStart_.end() - 1);
  for (size_t i = 0; i < edges_.size(); ++i) {
    int b0, b1;
    bandsOf(edges_[i], &b0, &b1);
    for (int b = b0; b <= b1; ++b) bandEdges_[fill[b]++] = static_cast<uint32_t>(i);
  }
}

int TrimRegion::Band(double v) const {
  const double b = std::floor((v - lowV_) / bandHeight_);
  return b >= bands_ - 1 ? bands_ - 1 : b > 0.0 ? static_cast<int>(b) : 0;  // NaN: 0
}

template <class Visit>
void TrimRegion::ForBands(double v0, double v1, Visit visit) const {
  const int b0 = Band(v0), b1 = Band(v1);
  for (int b = b0; b <= b1; ++b)
    for (uint32_t k = bandStart_[b]; k < bandStart_[b + 1]; ++k) visit(edges_[bandEdges_[k]]);
}

bool TrimRegion::Inside(double u, double v) const {
  if (!(v >= lowV_ && v <= highV_ && u <= highU_)) return false;  // NaN too
  const int b = Band(v);
  bool inside = false;
  for (uint32_t k = bandStart_[b]; k < bandStart_[b + 1]; ++k) {
    const Edge& e = edges_[bandEdges_[k]];
    if ((e.v0 > v) != (e.v1 > v)) {
      const double x = e.u0 + (v - e.v0) * (e.u1 - e.u0) / (e.v1 - e.v0);
      if (x > u) inside = !inside;
    }
  }
  return inside;
}

TrimRegion::Cover TrimRegion::Classify(double u0, double u1, double v0, double v1) const {
  bool meets = false;
  if (v1 >= lowV_ && v0 <= highV_ && u1 >= lowU_ && u0 <= highU_) {
    ForBands(v0, v1, [&](const Edge& e) {
      if (meets) return;
      // Liang-Barsky: does the segment reach the closed rectangle?
      double t0 = 0.0, t1 = 1.0;
      const double du = e.u1 - e.u0, dv = e.v1 - e.v0;
      auto clip = [&](double p, double q) {
        if (p == 0.0) return q >= 0.0;
        const double r = q / p;
        if (p < 0.0) {
          if (r > t1) return false;
          t0 = std::max(t0, r);
        } else {
          if (r < t0) return false;
          t1 = std::min(t1, r);
        }
        return true;
      };
      if (clip(-du, e.u0 - u0) && clip(du, u1 - e.u0) && clip(-dv, e.v0 - v0) && clip(dv, v1 - e.v0))
        meets = true;
    });
  }
  if (meets) return Cover::Partial;
  return KeepsPoint(0.5 * (u0 + u1), 0.5 * (v0 + v1)) ? Cover::Kept : Cover::Removed;
}

}  // namespace primitives

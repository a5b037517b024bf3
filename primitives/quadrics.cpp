#include "primitives/quadrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "primitives/parametric.h"

namespace primitives {
namespace {

constexpr double kPi = std::numbers::pi;

double Radians(double degrees) { return degrees * (kPi / 180.0); }

/// A closed interval [lo, hi].
struct Interval {
  double lo, hi;
};

Interval Sorted(double a, double b) { return {std::min(a, b), std::max(a, b)}; }

Interval Product(Interval a, Interval b) {
  double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}

// True when some x + 2 pi k lies in [a, b].
bool HoldsAngle(Interval angles, double x) {
  double k = std::ceil((angles.lo - x) / (2.0 * kPi));
  return x + 2.0 * kPi * k <= angles.hi;
}

Interval CosRange(Interval angles) {
  Interval r = Sorted(std::cos(angles.lo), std::cos(angles.hi));
  if (HoldsAngle(angles, 0.0)) r.hi = 1.0;
  if (HoldsAngle(angles, kPi)) r.lo = -1.0;
  return r;
}

Interval SinRange(Interval angles) {
  Interval r = Sorted(std::sin(angles.lo), std::sin(angles.hi));
  if (HoldsAngle(angles, 0.5 * kPi)) r.hi = 1.0;
  if (HoldsAngle(angles, -0.5 * kPi)) r.lo = -1.0;
  return r;
}

// The profile of a surface of revolution over a v interval: distance from
// the z axis and height.
struct Profile {
  Interval radius, z;
  bool anyAngle = false;  ///< the profile point itself turns (hyperboloid)
};

// Each shape gives P and its derivatives along theta and v in object space.
// The cosine and sine of an angle that is a function of v, kept for the
// last v asked (a grid's vertices come row by row, one v per row).
struct AngleCache {
  double v = 0.0, c = 1.0, s = 0.0;
  bool valid = false;
  template <class Angle>
  void At(double at, Angle angle, double* cosine, double* sine) {
    if (!valid || !(at == v)) {
      const double a = angle();
      c = std::cos(a);
      s = std::sin(a);
      v = at;
      valid = true;
    }
    *cosine = c;
    *sine = s;
  }
};

struct SphereShape {
  double r, phiMin, phiMax;
  void Eval(double ct, double st, double v, AngleCache& cache, Vec3* P, Vec3* dPdTheta, Vec3* dPdv) const {
    double cp, sp;
    cache.At(v, [&] { return phiMin + v * (phiMax - phiMin); }, &cp, &sp);
    *P = Vec3(r * ct * cp, r * st * cp, r * sp);
    *dPdTheta = Vec3(-r * st * cp, r * ct * cp, 0.0);
    *dPdv = (phiMax - phiMin) * Vec3(-r * ct * sp, -r * st * sp, r * cp);
  }
  Profile Over(double v0, double v1) const {
    Interval phi = Sorted(phiMin + v0 * (phiMax - phiMin), phiMin + v1 * (phiMax - phiMin));
    return {Product({r, r}, CosRange(phi)), Product({r, r}, SinRange(phi))};
  }
};

struct ConeShape {
  double height, r;
  void Eval(double ct, double st, double v, AngleCache& cache, Vec3* P, Vec3* dPdTheta, Vec3* dPdv) const {
    (void)cache;
    double rv = r * (1.0 - v);
    *P = Vec3(rv * ct, rv * st, v * height);
    *dPdTheta = Vec3(-rv * st, rv * ct, 0.0);
    *dPdv = Vec3(-r * ct, -r * st, height);
  }
  Profile Over(double v0, double v1) const {
    return {Sorted(r * (1.0 - v0), r * (1.0 - v1)), Sorted(v0 * height, v1 * height)};
  }
};

struct CylinderShape {
  double r, zMin, zMax;
  void Eval(double ct, double st, double v, AngleCache& cache, Vec3* P, Vec3* dPdTheta, Vec3* dPdv) const {
    (void)cache;
    *P = Vec3(r * ct, r * st, zMin + v * (zMax - zMin));
    *dPdTheta = Vec3(-r * st, r * ct, 0.0);
    *dPdv = Vec3(0.0, 0.0, zMax - zMin);
  }
  Profile Over(double v0, double v1) const {
    return {{r, r}, Sorted(zMin + v0 * (zMax - zMin), zMin + v1 * (zMax - zMin))};
  }
};

struct HyperboloidShape {
  Vec3 p1, p2;
  void Eval(double ct, double st, double v, AngleCache& cache, Vec3* P, Vec3* dPdTheta, Vec3* dPdv) const {
    (void)cache;
    Vec3 q = (1.0 - v) * p1 + v * p2, d = p2 - p1;
    *P = Vec3(q.x * ct - q.y * st, q.x * st + q.y * ct, q.z);
    *dPdTheta = Vec3(-q.x * st - q.y * ct, q.x * ct - q.y * st, 0.0);
    *dPdv = Vec3(d.x * ct - d.y * st, d.x * st + d.y * ct, d.z);
  }
  Profile Over(double v0, double v1) const {
    // Largest distance from the axis over the segment: at an end point.
    Vec3 a = (1.0 - v0) * p1 + v0 * p2, b = (1.0 - v1) * p1 + v1 * p2;
    double far = std::max(std::hypot(a.x, a.y), std::hypot(b.x, b.y));
    return {{-far, far}, Sorted(a.z, b.z), true};
  }
};

struct ParaboloidShape {
  double rMax, zMin, zMax;
  void Eval(double ct, double st, double v, AngleCache& cache, Vec3* P, Vec3* dPdTheta, Vec3* dPdv) const {
    (void)cache;
    double z = zMin + v * (zMax - zMin);
    double ratio = zMax != 0.0 ? std::max(z / zMax, 0.0) : 0.0;
    double rz = rMax * std::sqrt(ratio);
    // dr/dv = rmax (zmax - zmin) / (2 zmax sqrt(z/zmax)); kept finite at the apex.
    double drdv = zMax != 0.0
                      ? rMax * (zMax - zMin) / (2.0 * zMax * std::sqrt(std::max(ratio, 1e-12)))
                      : 0.0;
    *P = Vec3(rz * ct, rz * st, z);
    *dPdTheta = Vec3(-rz * st, rz * ct, 0.0);
    *dPdv = Vec3(drdv * ct, drdv * st, zMax - zMin);
  }
  Profile Over(double v0, double v1) const {
    Vec3 a, b, unused;
    AngleCache cache;
    Eval(1.0, 0.0, v0, cache, &a, &unused, &unused);  // theta = 0
    Eval(1.0, 0.0, v1, cache, &b, &unused, &unused);
    return {Sorted(a.x, b.x), Sorted(a.z, b.z)};
  }
};

struct DiskShape {
  double height, r;
  void Eval(double ct, double st, double v, AngleCache& cache, Vec3* P, Vec3* dPdTheta, Vec3* dPdv) const {
    (void)cache;
    double rv = r * (1.0 - v);
    *P = Vec3(rv * ct, rv * st, height);
    *dPdTheta = Vec3(-rv * st, rv * ct, 0.0);
    *dPdv = Vec3(-r * ct, -r * st, 0.0);
  }
  Profile Over(double v0, double v1) const {
    return {Sorted(r * (1.0 - v0), r * (1.0 - v1)), {height, height}};
  }
};

struct TorusShape {
  double majorRadius, minorRadius, phiMin, phiMax;
  bool fullPhi;
  void Eval(double ct, double st, double v, AngleCache& cache, Vec3* P, Vec3* dPdTheta, Vec3* dPdv) const {
    double cp, sp;
    cache.At(v, [&] { return fullPhi && v == 1.0 ? phiMin : phiMin + v * (phiMax - phiMin); }, &cp, &sp);
    double rho = majorRadius + minorRadius * cp;
    *P = Vec3(rho * ct, rho * st, minorRadius * sp);
    *dPdTheta = Vec3(-rho * st, rho * ct, 0.0);
    *dPdv = (phiMax - phiMin) * Vec3(-minorRadius * sp * ct, -minorRadius * sp * st, minorRadius * cp);
  }
  Profile Over(double v0, double v1) const {
    Interval phi = Sorted(phiMin + v0 * (phiMax - phiMin), phiMin + v1 * (phiMax - phiMin));
    Interval c = Product({minorRadius, minorRadius}, CosRange(phi));
    return {{majorRadius + c.lo, majorRadius + c.hi},
            Product({minorRadius, minorRadius}, SinRange(phi))};
  }
};

// A quadric piece: theta = u thetamax, the shape gives the rest.
template <class Shape>
class Quadric final : public ParametricSurface {
 public:
  Quadric(std::shared_ptr<const SurfaceShared> shared, const ParamRange& range, const Shape& shape,
          double thetaMax, bool fullTheta)
      : ParametricSurface(std::move(shared), range),
        shape_(shape),
        thetaMax_(thetaMax),
        fullTheta_(fullTheta) {}

  Bound3 Bound() const override {
    Interval theta = Sorted(range_.u0 * thetaMax_, range_.u1 * thetaMax_);
    Profile profile = shape_.Over(range_.v0, range_.v1);
    Interval x = profile.radius, y = profile.radius;
    if (!profile.anyAngle) {
      x = Product(profile.radius, CosRange(theta));
      y = Product(profile.radius, SinRange(theta));
    }
    Bound3 object(Vec3(x.lo, y.lo, profile.z.lo), Vec3(x.hi, y.hi, profile.z.hi));
    Bound3 camera = object.Transformed(shared_->setup.cameraFromObject);
    // Room for the rounding of grid values to float.
    double extent = std::max({std::abs(camera.min.x), std::abs(camera.min.y),
                              std::abs(camera.min.z), std::abs(camera.max.x),
                              std::abs(camera.max.y), std::abs(camera.max.z)});
    Vec3 pad(1e-6 * extent + 1e-30);
    return Bound3(camera.min - pad, camera.max + pad);
  }

 protected:
  void EvaluateGeometry(const double* u, const double* v, size_t n, Vec3* P, Vec3* dPdu,
                        Vec3* dPdv) const override {
    const Matrix4& m = shared_->setup.cameraFromObject;
    // A grid's vertices come row by row: every row has the same angles
    // theta (the cosines and sines of the first row serve the others) and
    // each row one v (the shape's angle of v is computed once per row).
    const size_t row = RowLength(v, n);
    thread_local std::vector<double> cosTheta, sinTheta;
    cosTheta.resize(n);
    sinTheta.resize(n);
    AngleCache cache;
    for (size_t k = 0; k < n; ++k) {
      if (k >= row && u[k] == u[k - row]) {
        cosTheta[k] = cosTheta[k - row];
        sinTheta[k] = sinTheta[k - row];
      } else {
        const double theta = fullTheta_ && u[k] == 1.0 ? 0.0 : u[k] * thetaMax_;
        cosTheta[k] = std::cos(theta);
        sinTheta[k] = std::sin(theta);
      }
      Vec3 p, dTheta, dv;
      shape_.Eval(cosTheta[k], sinTheta[k], v[k], cache, &p, &dTheta, &dv);
      P[k] = m.TransformPoint(p);
      dPdu[k] = m.TransformVector(dTheta * thetaMax_);
      dPdv[k] = m.TransformVector(dv);
    }
  }
  void BuildStencils(const double* u, const double* v, size_t n, VertexStencil* out) const override {
    for (size_t k = 0; k < n; ++k) {
      VertexStencil& s = out[k];
      for (int c = 0; c < 4; ++c) s.varying[c] = s.faceVarying[c] = c;
      s.s = u[k];
      s.t = v[k];
    }
  }
  std::unique_ptr<ParametricSurface> WithRange(const ParamRange& range) const override {
    return std::make_unique<Quadric>(shared_, range, shape_, thetaMax_, fullTheta_);
  }

 private:
  Shape shape_;
  double thetaMax_;  ///< radians
  bool fullTheta_;
};

template <class Shape>
std::unique_ptr<Primitive> MakeQuadric(const rib::Request& request, const PrimitiveSetup& setup,
                                       rib::DiagnosticSink& sink, const Shape& shape,
                                       double thetaMaxDegrees) {
  rib::StorageCounts counts;
  std::string error;
  if (!rib::ComputeStorageCounts(request, setup.uStep, setup.vStep, &counts, &error)) {
    sink.Error(request.loc, std::string(rib::RequestName(request.id)) + ": " + error);
    return nullptr;
  }
  PrimVarSet vars;
  ReadPrimVars(request, counts, false, &vars, sink);
  auto shared = std::make_shared<SurfaceShared>();
  shared->Init(setup, std::move(vars));
  bool full = std::abs(thetaMaxDegrees) == 360.0;
  return std::make_unique<Quadric<Shape>>(shared, ParamRange{}, shape, Radians(thetaMaxDegrees),
                                          full);
}

// Positional floats of a quadric; false (reported) when some are missing.
bool Floats(const rib::Request& request, size_t count, rib::DiagnosticSink& sink) {
  if (request.args.size() >= count) return true;
  sink.Error(request.loc, std::string(rib::RequestName(request.id)) + ": needs " +
                              std::to_string(count) + " arguments");
  return false;
}

}  // namespace

std::unique_ptr<Primitive> Sphere::Create(const rib::Request& request, const PrimitiveSetup& setup,
                                          rib::DiagnosticSink& sink) {
  if (!Floats(request, 4, sink)) return nullptr;
  double r = request.F(0), zMin = request.F(1), zMax = request.F(2);
  auto phi = [&](double z, double fallback) {
    return r != 0.0 ? std::asin(std::clamp(z / r, -1.0, 1.0)) : fallback;
  };
  return MakeQuadric(request, setup, sink,
                     SphereShape{r, phi(zMin, -0.5 * kPi), phi(zMax, 0.5 * kPi)}, request.F(3));
}

std::unique_ptr<Primitive> Cone::Create(const rib::Request& request, const PrimitiveSetup& setup,
                                        rib::DiagnosticSink& sink) {
  if (!Floats(request, 3, sink)) return nullptr;
  return MakeQuadric(request, setup, sink, ConeShape{request.F(0), request.F(1)}, request.F(2));
}

std::unique_ptr<Primitive> Cylinder::Create(const rib::Request& request,
                                            const PrimitiveSetup& setup,
                                            rib::DiagnosticSink& sink) {
  if (!Floats(request, 4, sink)) return nullptr;
  return MakeQuadric(request, setup, sink,
                     CylinderShape{request.F(0), request.F(1), request.F(2)}, request.F(3));
}

std::unique_ptr<Primitive> Hyperboloid::Create(const rib::Request& request,
                                               const PrimitiveSetup& setup,
                                               rib::DiagnosticSink& sink) {
  if (!Floats(request, 7, sink)) return nullptr;
  HyperboloidShape shape{Vec3(request.F(0), request.F(1), request.F(2)),
                         Vec3(request.F(3), request.F(4), request.F(5))};
  return MakeQuadric(request, setup, sink, shape, request.F(6));
}

std::unique_ptr<Primitive> Paraboloid::Create(const rib::Request& request,
                                              const PrimitiveSetup& setup,
                                              rib::DiagnosticSink& sink) {
  if (!Floats(request, 4, sink)) return nullptr;
  return MakeQuadric(request, setup, sink,
                     ParaboloidShape{request.F(0), request.F(1), request.F(2)}, request.F(3));
}

std::unique_ptr<Primitive> Disk::Create(const rib::Request& request, const PrimitiveSetup& setup,
                                        rib::DiagnosticSink& sink) {
  if (!Floats(request, 3, sink)) return nullptr;
  return MakeQuadric(request, setup, sink, DiskShape{request.F(0), request.F(1)}, request.F(2));
}

std::unique_ptr<Primitive> Torus::Create(const rib::Request& request, const PrimitiveSetup& setup,
                                         rib::DiagnosticSink& sink) {
  if (!Floats(request, 5, sink)) return nullptr;
  double phiMin = request.F(2), phiMax = request.F(3);
  TorusShape shape{request.F(0), request.F(1), Radians(phiMin), Radians(phiMax),
                   std::abs(phiMax - phiMin) == 360.0};
  return MakeQuadric(request, setup, sink, shape, request.F(4));
}

}  // namespace primitives

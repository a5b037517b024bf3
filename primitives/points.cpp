#include "primitives/points.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "glm/geometric.hpp"
#include "primitives/parametric.h"
#include "primitives/primvars.h"

namespace primitives {
namespace {

using rib::StorageClass;

// Every point of one request, in camera space, in chunk order: slot k
// holds point order[k] of the request (its variables' item).
struct PointsData {
  std::vector<Vec3> positions;
  std::vector<float> diameters;  // camera space, per point
  std::vector<uint32_t> order;
  std::vector<Bound3> chunkBounds;
  bool orthographic = false;
  PrimitiveSetup setup;
  Matrix4 normalMatrix;
  PrimVarSet vars;
};

size_t ChunkCount(size_t points) { return (points + Points::kPointsPerChunk - 1) / Points::kPointsPerChunk; }

// Spreads the low 16 bits of x to the even bits.
uint32_t Spread(uint32_t x) {
  x &= 0xffff;
  x = (x | (x << 8)) & 0x00ff00ff;
  x = (x | (x << 4)) & 0x0f0f0f0f;
  x = (x | (x << 2)) & 0x33333333;
  x = (x | (x << 1)) & 0x55555555;
  return x;
}

// The order that makes chunks compact on screen: the points sorted along a
// Morton (Z-order) curve over their projection (x/z, y/z in perspective;
// points behind the eye last), ties by index (deterministic).
std::vector<uint32_t> ScreenOrder(const std::vector<Vec3>& p, bool orthographic) {
  const size_t n = p.size();
  std::vector<double> sx(n), sy(n);
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (size_t k = 0; k < n; ++k) {
    const bool front = orthographic || p[k].z > 0.0;
    sx[k] = front ? (orthographic ? p[k].x : p[k].x / p[k].z) : NAN;
    sy[k] = front ? (orthographic ? p[k].y : p[k].y / p[k].z) : NAN;
    if (std::isfinite(sx[k]) && std::isfinite(sy[k])) {
      x0 = std::min(x0, sx[k]);
      x1 = std::max(x1, sx[k]);
      y0 = std::min(y0, sy[k]);
      y1 = std::max(y1, sy[k]);
    }
  }
  std::vector<uint64_t> key(n);  // 33 bits of Morton code; stable_sort keeps index order on ties
  const double fx = x1 > x0 ? 65535.0 / (x1 - x0) : 0.0, fy = y1 > y0 ? 65535.0 / (y1 - y0) : 0.0;
  for (size_t k = 0; k < n; ++k) {
    uint64_t code = uint64_t(1) << 32;  // behind the eye or not finite: last
    if (std::isfinite(sx[k]) && std::isfinite(sy[k]))
      code = Spread(uint32_t((sx[k] - x0) * fx)) | (Spread(uint32_t((sy[k] - y0) * fy)) << 1);
    key[k] = code;
  }
  std::vector<uint32_t> order(n);
  for (size_t k = 0; k < n; ++k) order[k] = uint32_t(k);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key[a] < key[b]; });
  return order;
}

// Points [first, last): one grid.
class PointsChunk final : public Primitive {
 public:
  PointsChunk(std::shared_ptr<const PointsData> data, size_t first, size_t last, const Bound3& bound)
      : data_(std::move(data)), first_(first), last_(last), bound_(bound) {}

  Bound3 Bound() const override { return bound_; }

  void Split(SplitDirection, std::vector<std::unique_ptr<Primitive>>& out) const override {
    if (last_ - first_ < 2) return;
    const size_t middle = first_ + (last_ - first_) / 2;
    out.push_back(std::make_unique<PointsChunk>(data_, first_, middle, BoundOf(first_, middle)));
    out.push_back(std::make_unique<PointsChunk>(data_, middle, last_, BoundOf(middle, last_)));
  }

  bool FixedDice(int* nu, int* nv) const override {
    *nu = static_cast<int>(last_ - first_) - 1;
    *nv = 0;
    return true;
  }

  void Dice(int, int, const GridFields& wanted, Grid& out) const override {
    const PointsData& d = *data_;
    const size_t n = last_ - first_;
    out.Reset(static_cast<int>(n) - 1, 0, wanted.bits);
    out.points = true;
    out.width.assign(d.diameters.begin() + static_cast<std::ptrdiff_t>(first_),
                     d.diameters.begin() + static_cast<std::ptrdiff_t>(last_));
    for (size_t k = 0; k < n; ++k) {
      const int i = static_cast<int>(k);
      const Vec3& p = d.positions[first_ + k];
      // Towards the eye, and an orthonormal pair across the view with dPdu ^ dPdv = N.
      Vec3 normal = d.orthographic ? Vec3(0, 0, -1) : -p;
      const double len = glm::length(normal);
      normal = len > 0.0 && std::isfinite(len) ? normal / len : Vec3(0, 0, -1);
      Vec3 across = glm::cross(Vec3(0, 1, 0), normal);
      if (glm::length(across) < 1e-6) across = glm::cross(Vec3(1, 0, 0), normal);
      across = glm::normalize(across);
      const Vec3 down = glm::cross(normal, across);
      auto store = [&](std::vector<float>& plane, const Vec3& value) {
        out.Set3(plane, i, reyes::Vec3f(float(value.x), float(value.y), float(value.z)));
      };
      if (wanted.Has(GridField::P)) store(out.P, p);
      if (wanted.Has(GridField::Ng)) store(out.Ng, normal);
      if (wanted.Has(GridField::N)) store(out.N, normal);
      if (wanted.Has(GridField::dPdu)) store(out.dPdu, across);
      if (wanted.Has(GridField::dPdv)) store(out.dPdv, down);
      if (wanted.Has(GridField::u)) out.u[k] = 0.5f;
      if (wanted.Has(GridField::v)) out.v[k] = 0.5f;
      if (wanted.Has(GridField::du)) out.du[k] = 0.0f;
      if (wanted.Has(GridField::dv)) out.dv[k] = 0.0f;
    }
    const bool wantsVars = wanted.Has(GridField::s) || wanted.Has(GridField::t) || wanted.Has(GridField::Cs) ||
                           wanted.Has(GridField::Os) || wanted.Has(GridField::Variables);
    if (!wantsVars) return;
    std::vector<VertexStencil> stencils(n);
    for (size_t k = 0; k < n; ++k) {
      VertexStencil& st = stencils[k];
      const int item = static_cast<int>(d.order[first_ + k]);
      for (int c = 0; c < 4; ++c) st.varying[c] = st.faceVarying[c] = item;
      st.vertexCount = 1;
      st.vertexItems[0] = item;
      st.vertexWeights[0] = 1.0;
    }
    std::vector<double> half(n, 0.5);
    // "N" of the request is not used: the disks face the eye.
    GridFields fields = wanted;
    fields.bits &= ~static_cast<uint32_t>(GridField::N);
    FillPrimVars(d.vars, d.setup, d.normalMatrix, stencils.data(), half, half, fields, out);
  }

 private:
  Bound3 BoundOf(size_t first, size_t last) const {
    Bound3 b;
    for (size_t k = first; k < last; ++k) {
      const Vec3 r(0.5 * data_->diameters[k]);
      b.Extend(data_->positions[k] - r);
      b.Extend(data_->positions[k] + r);
    }
    return b.IsEmpty() ? b : Padded(b);
  }

  std::shared_ptr<const PointsData> data_;
  size_t first_, last_;
  Bound3 bound_;
};

// Chunks [first, last) of a request.
class PointsRange final : public PartRange {
 public:
  PointsRange(std::shared_ptr<const PointsData> data, size_t first, size_t last)
      : PartRange(first, last), data_(std::move(data)) {}

  Bound3 Bound() const override {
    Bound3 b;
    for (size_t i = first_; i < last_; ++i) b.Extend(data_->chunkBounds[i]);
    return b;
  }
  bool PartsShareDensity() const override { return false; }

 protected:
  std::unique_ptr<Primitive> WithParts(size_t first, size_t last) const override {
    return std::make_unique<PointsRange>(data_, first, last);
  }
  void AppendPart(size_t i, std::vector<std::unique_ptr<Primitive>>& out) const override {
    const size_t first = i * Points::kPointsPerChunk;
    const size_t last = std::min(data_->positions.size(), first + Points::kPointsPerChunk);
    out.push_back(std::make_unique<PointsChunk>(data_, first, last, data_->chunkBounds[i]));
  }

 private:
  std::shared_ptr<const PointsData> data_;
};

}  // namespace

std::unique_ptr<Primitive> Points::Create(const rib::Request& request, const PrimitiveSetup& setup,
                                          rib::DiagnosticSink& sink) {
  rib::StorageCounts counts;
  const rib::Parameter* position = CountedPositions(request, setup, "Points", &counts, sink);
  if (!position) return nullptr;
  const size_t n = position->floats.size() / 3;
  if (n == 0) return nullptr;
  if (n > size_t(INT32_MAX)) {
    sink.Error(request.loc, "Points: more than 2^31 points; not rendered");
    return nullptr;
  }
  auto data = std::make_shared<PointsData>();
  ReadPrimVars(request, counts, true, &data->vars, sink);
  Widths widths;
  if (!TakeWidths(request, &data->vars, &widths, sink)) return nullptr;
  data->orthographic = setup.orthographic;
  data->setup = setup;
  data->normalMatrix = setup.cameraFromObject.Inverse().Transposed();
  const double scale = LengthScale(setup.cameraFromObject);
  const std::vector<float>& f = position->floats;
  data->positions.resize(n);
  data->diameters.resize(n);
  const bool perPoint = !widths.values.empty() && widths.storage != StorageClass::Constant &&
                        widths.storage != StorageClass::Uniform;
  const double all = !widths.values.empty() && !perPoint ? widths.values[0] : widths.constant;
  std::vector<Vec3> positions(n);
  for (size_t k = 0; k < n; ++k)
    positions[k] = setup.cameraFromObject.TransformPoint(Vec3(f[3 * k], f[3 * k + 1], f[3 * k + 2]));
  if (setup.keepPointOrder) {
    data->order.resize(n);
    for (size_t k = 0; k < n; ++k) data->order[k] = uint32_t(k);
  } else {
    data->order = ScreenOrder(positions, setup.orthographic);
  }
  for (size_t k = 0; k < n; ++k) {
    const uint32_t item = data->order[k];
    data->positions[k] = positions[item];
    data->diameters[k] = static_cast<float>((perPoint ? double(widths.values[item]) : all) * scale);
  }
  const size_t chunks = ChunkCount(n);
  data->chunkBounds.resize(chunks);
  for (size_t c = 0; c < chunks; ++c) {
    Bound3 b;
    for (size_t k = c * kPointsPerChunk; k < std::min(n, (c + 1) * kPointsPerChunk); ++k) {
      const Vec3 r(0.5 * data->diameters[k]);
      b.Extend(data->positions[k] - r);
      b.Extend(data->positions[k] + r);
    }
    data->chunkBounds[c] = Padded(b);
  }
  std::shared_ptr<const PointsData> frozen = std::move(data);
  if (chunks == 1) return std::make_unique<PointsChunk>(frozen, 0, n, frozen->chunkBounds[0]);
  return std::make_unique<PointsRange>(frozen, 0, chunks);
}

}  // namespace primitives

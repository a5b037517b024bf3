#include "hider/shaded_grid.h"

namespace hider {

void ShadedGridStorage::Resize(int nuIn, int nvIn) {
  nu = nuIn;
  nv = nvIn;
  const std::size_t n = std::size_t(nu + 1) * std::size_t(nv + 1);
  x.assign(n, 0.0f);
  y.assign(n, 0.0f);
  z.assign(n, 1.0f);
  for (int c = 0; c < 3; ++c) {
    ci[c].assign(n, 0.0f);
    oi[c].assign(n, 1.0f);
  }
  radius.clear();
  keyTimes.clear();
  keyX.clear();
  keyY.clear();
  keyZ.clear();
  for (auto& aov : aovData) aov.second.assign(n * std::size_t(aovComponents[&aov - aovData.data()]), 0.0f);
}

float* ShadedGridStorage::AddAov(const std::string& name, int components) {
  const std::size_t n = std::size_t(nu + 1) * std::size_t(nv + 1);
  aovData.emplace_back(name, std::vector<float>(n * std::size_t(components), 0.0f));
  aovComponents.push_back(components);
  return aovData.back().second.data();
}

void ShadedGridStorage::SetColor(std::size_t k, float r, float g, float b) {
  ci[0][k] = r;
  ci[1][k] = g;
  ci[2][k] = b;
}

void ShadedGridStorage::SetOpacity(std::size_t k, float r, float g, float b) {
  oi[0][k] = r;
  oi[1][k] = g;
  oi[2][k] = b;
}

ShadedGrid ShadedGridStorage::View() const {
  ShadedGrid g;
  g.nu = nu;
  g.nv = nv;
  g.x = x.data();
  g.y = y.data();
  g.z = z.data();
  for (int c = 0; c < 3; ++c) {
    g.ci[c] = ci[c].data();
    g.oi[c] = oi[c].data();
  }
  for (std::size_t a = 0; a < aovData.size(); ++a)
    g.aovs.push_back({aovData[a].first, aovComponents[a], aovData[a].second.data()});
  g.matte = matte;
  g.interpolation = interpolation;
  g.radius = radius.empty() ? nullptr : radius.data();
  if (mask && maskU.size() == g.VertexCount() && maskV.size() == g.VertexCount()) {
    g.mask = mask.get();
    g.maskU = maskU.data();
    g.maskV = maskV.data();
  }
  const std::size_t keys = keyTimes.size();
  if (keys >= 2 && keyX.size() == keys * g.VertexCount() && keyY.size() == keyX.size() &&
      keyZ.size() == keyX.size()) {
    g.motionKeys = int(keys);
    g.keyTimes = keyTimes.data();
    g.keyX = keyX.data();
    g.keyY = keyY.data();
    g.keyZ = keyZ.data();
  }
  return g;
}

}  // namespace hider

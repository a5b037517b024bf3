#include "reyes/pipeline/aov.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "reyes/pipeline/shading.h"
#include "rib/declarations.h"
#include "slvm/program_type.h"

namespace reyes {
namespace {

std::string Trim(std::string s) {
  s.erase(0, std::min(s.size(), s.find_first_not_of(' ')));
  s.erase(s.find_last_not_of(' ') + 1);
  return s;
}

bool IsLetterMode(std::string item) {
  for (char& c : item) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* m : {"rgb", "rgba", "rgbz", "rgbaz", "a", "z", "az"})
    if (item == m) return true;
  return false;
}

/// The hider type of a RIB declaration, "" when an AOV cannot have it.
std::string TypeOfDeclaration(const rib::Declaration& d) {
  if (d.isArray || d.arraySize != 1) return "";
  switch (d.type) {
    case rib::DataType::Float:
      return "float";
    case rib::DataType::Color:
      return d.colorSamples == 3 ? "color" : "";
    case rib::DataType::Point:
      return "point";
    case rib::DataType::Vector:
      return "vector";
    case rib::DataType::Normal:
      return "normal";
    default:
      return "";
  }
}

/// The standard globals an AOV may name, and their types.
struct GlobalAov {
  const char* name;
  const char* type;
  GridField field;  ///< what the dicer fills for it (P for those derived from P)
};
constexpr GlobalAov kGlobals[] = {
    {"P", "point", GridField::P},        {"N", "normal", GridField::N},
    {"Ng", "normal", GridField::Ng},     {"I", "vector", GridField::P},
    {"E", "point", GridField::P},        {"dPdu", "vector", GridField::dPdu},
    {"dPdv", "vector", GridField::dPdv}, {"Cs", "color", GridField::Cs},
    {"Os", "color", GridField::Os},      {"Ci", "color", GridField::P},
    {"Oi", "color", GridField::P},       {"s", "float", GridField::s},
    {"t", "float", GridField::t},        {"u", "float", GridField::u},
    {"v", "float", GridField::v},        {"du", "float", GridField::du},
    {"dv", "float", GridField::dv},      {"time", "float", GridField::P},
};

const GlobalAov* FindGlobal(const std::string& name) {
  for (const GlobalAov& g : kGlobals)
    if (name == g.name) return &g;
  return nullptr;
}

/// The diced plane(s) of a global, or null (count = floats per plane set).
const std::vector<float>* DicedPlanes(const Grid& grid, const std::string& name) {
  static const std::pair<const char*, std::vector<float> Grid::*> kPlanes[] = {
      {"P", &Grid::P},       {"N", &Grid::N},   {"Ng", &Grid::Ng}, {"dPdu", &Grid::dPdu},
      {"dPdv", &Grid::dPdv}, {"Cs", &Grid::Cs}, {"Os", &Grid::Os}, {"s", &Grid::s},
      {"t", &Grid::t},       {"u", &Grid::u},   {"v", &Grid::v},   {"du", &Grid::du},
      {"dv", &Grid::dv},
  };
  for (const auto& [n, member] : kPlanes)
    if (name == n) return &(grid.*member);
  return nullptr;
}

}  // namespace

std::string AovTypeName(int slvmBaseType, int arrayLen) {
  if (arrayLen != 0) return "";
  switch (static_cast<slvm::BaseType>(slvmBaseType)) {
    case slvm::BaseType::Float:
      return "float";
    case slvm::BaseType::Color:
      return "color";
    case slvm::BaseType::Point:
      return "point";
    case slvm::BaseType::Vector:
      return "vector";
    case slvm::BaseType::Normal:
      return "normal";
    default:
      return "";
  }
}

std::string ResolveDisplayMode(const Display& d, const Options& options,
                               const OutputTypeLookup& lookup,
                               std::vector<hider::AovChannel>* aovs) {
  std::string mode;
  for (size_t start = 0; start <= d.mode.size();) {
    const size_t end = std::min(d.mode.find(',', start), d.mode.size());
    std::string item = Trim(d.mode.substr(start, end - start));
    start = end + 1;
    if (item.empty()) continue;
    if (!mode.empty()) mode += ",";
    if (IsLetterMode(item)) {
      mode += item;
      continue;
    }
    std::string name = item, type;
    if (item.find(' ') != std::string::npos) {
      // An inline declaration: "varying color diffuse".
      rib::Declaration decl;
      std::string error;
      if (!rib::ParseDeclaration(item, &decl, &name, &error) || name.empty())
        throw std::invalid_argument("channel \"" + item +
                                    "\": " + (error.empty() ? "no name" : error));
      type = TypeOfDeclaration(decl);
      if (type.empty())
        throw std::invalid_argument("channel \"" + item +
                                    "\": an output variable is a float, color, point, "
                                    "vector or normal");
    }
    auto fromDeclaration = [&](const std::string& text) {
      rib::Declaration decl;
      std::string error, dummy;
      if (rib::ParseDeclaration(text, &decl, nullptr, &error)) type = TypeOfDeclaration(decl);
    };
    if (type.empty())
      for (const DisplayChannel& dc : options.displayChannels) {
        rib::Declaration decl;
        std::string dcName, error;
        if (rib::ParseDeclaration(dc.channel, &decl, &dcName, &error) && dcName == name) {
          type = TypeOfDeclaration(decl);
          break;
        }
      }
    if (type.empty()) {
      auto it = d.declared.find(name);
      if (it != d.declared.end()) fromDeclaration(it->second);
    }
    if (type.empty())
      if (const GlobalAov* g = FindGlobal(name)) type = g->type;
    if (type.empty() && lookup) type = lookup(name);
    if (type.empty())
      throw std::invalid_argument(
          "unknown channel \"" + name +
          "\": not a global variable, not declared (Declare, DisplayChannel or "
          "inline \"varying color " +
          name + "\"), and no bound shader has an output parameter of that name");
    mode += name;
    auto same = std::find_if(aovs->begin(), aovs->end(),
                             [&](const hider::AovChannel& a) { return a.name == name; });
    if (same == aovs->end()) {
      aovs->push_back({name, type});
    } else if (same->type != type) {
      throw std::invalid_argument("channel \"" + name + "\" is a " + type + " here but a " +
                                  same->type + " in another display");
    }
  }
  return mode;
}

void AddAovFields(const std::vector<hider::AovChannel>& aovs, GridFields& fields) {
  for (const hider::AovChannel& a : aovs)
    if (const GlobalAov* g = FindGlobal(a.name)) fields.Add(g->field);
}

void GatherAovs(const std::vector<hider::AovChannel>& aovs, const Grid& grid, GridShader* shader,
                const PrimitiveShading& shading, bool perspective, hider::ShadedGridStorage& out) {
  const size_t n = static_cast<size_t>(grid.VertexCount());
  for (const hider::AovChannel& a : aovs) {
    const int comps = a.Components();
    float* dst = out.AddAov(a.name, comps);
    auto fill = [&](const float* const* planes, int have) {
      for (int c = 0; c < comps; ++c)
        std::memcpy(dst + c * n, planes[std::min(c, have - 1)], n * sizeof(float));
    };
    if (a.name == "Ci" || a.name == "Oi") {
      const std::vector<float>* src = a.name == "Ci" ? out.ci : out.oi;
      const float* planes[3] = {src[0].data(), src[1].data(), src[2].data()};
      fill(planes, 3);
      continue;
    }
    if (shader && shader->FetchAov(a.name, comps, shading, dst)) continue;
    if (const std::vector<float>* diced = DicedPlanes(grid, a.name); diced && diced->size() >= n) {
      const int have = static_cast<int>(diced->size() / n);
      const float* planes[3] = {diced->data(), diced->data() + std::min(1, have - 1) * n,
                                diced->data() + std::min(2, have - 1) * n};
      fill(planes, have >= 3 ? 3 : 1);
      continue;
    }
    if (a.name == "I" && grid.P.size() >= 3 * n) {
      // From the eye to P (perspective), or along +z to P.
      if (perspective)
        std::memcpy(dst, grid.P.data(), 3 * n * sizeof(float));
      else
        std::memcpy(dst + 2 * n, grid.P.data() + 2 * n, n * sizeof(float));
      continue;
    }
    if (a.name == "E" || a.name == "time") continue;  // the eye at the origin; time 0
    out.aovData.pop_back();  // nothing to give: the hider counts the AOV as 0
    out.aovComponents.pop_back();
  }
}

}  // namespace reyes

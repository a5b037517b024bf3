#include "reyes/scene.h"

#include <map>

#include "primitives/primitive.h"
#include "rib/counts.h"

namespace reyes {

std::string SceneSummary(const Scene& scene) {
  const Options& o = scene.options;
  std::string s = "frame " + std::to_string(o.frameNumber) + ": " +
                  std::to_string(o.xResolution) + "x" + std::to_string(o.yResolution) + ", ";
  switch (o.projection) {
    case ProjectionKind::Perspective:
      s += "perspective fov " + std::to_string(o.fieldOfView);
      break;
    case ProjectionKind::Orthographic: s += "orthographic"; break;
    case ProjectionKind::None: s += "no projection"; break;
  }
  s += "\n";
  s += std::to_string(scene.lights.size()) + " light(s), " +
       std::to_string(scene.primitives.size()) + " primitive(s)";
  std::map<std::string_view, int> byKind;
  for (const Primitive& p : scene.primitives) ++byKind[rib::RequestName(p.Kind())];
  const char* separator = ": ";
  for (const auto& [kind, count] : byKind) {
    s += separator;
    s += std::string(kind) + " " + std::to_string(count);
    separator = ", ";
  }
  s += "\n";
  return s;
}

std::string NotRendered::Message() const {
  if (laterRelease)
    return what + ": a request of a later RenderMan release; " + std::to_string(count) +
           " skipped" + (rendered.empty() ? std::string() : ", " + rendered);
  return what + " is not rendered yet; " + std::to_string(count) + " skipped" +
         (rendered.empty() ? std::string() : " (" + rendered + ")");
}

bool IsRendered(rib::RequestId id) {
  using rib::RequestId;
  switch (id) {
    case RequestId::Interior:
    case RequestId::Exterior:
    case RequestId::Deformation:
    case RequestId::Imager: return false;
    case RequestId::Procedural:
    case RequestId::Geometry: return primitives::MakesPrimitive(id);
    default: return !rib::IsGeometric(id) || primitives::MakesPrimitive(id);
  }
}

}  // namespace reyes

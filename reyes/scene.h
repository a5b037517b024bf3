#pragma once
// What the graphics state hands to the renderer at WorldEnd: the frame's
// options and camera, its lights, and its primitives as records that the
// pipeline turns into primitive objects.

#include <memory>
#include <string>
#include <vector>

#include "reyes/attributes.h"
#include "reyes/core/moving_transform.h"
#include "reyes/core/space_table.h"
#include "reyes/options.h"
#include "rib/request.h"

namespace reyes {

/// One LightSource or AreaLightSource.
struct Light {
  std::string handle;  ///< the RIB handle (an integer handle in decimal)
  ShaderBinding shader;  ///< cameraFromShader = the transform at the call
  bool isArea = false;   ///< AreaLightSource: geometry with attributes->areaLight == index emits
  std::shared_ptr<const Attributes> attributes;  ///< the attributes at the call
};

/// One geometric primitive as declared: the request (one per motion key),
/// the attributes it froze and its object-to-camera transform.
struct Primitive {
  /// The geometry request (Sphere, PointsPolygons, ...): one per motion time;
  /// requests are shared between instances of the same object.
  std::vector<std::shared_ptr<const rib::Request>> keys;
  std::vector<float> times;  ///< MotionBegin times when keys.size() > 1, else empty
  std::shared_ptr<const Attributes> attributes;
  MovingTransform cameraFromObject;  ///< CTM at the call (p_camera = p_object · M)

  /// Which request this is.
  rib::RequestId Kind() const { return keys.front()->id; }
  /// The request at the first motion time (the only one when static).
  const rib::Request& Request() const { return *keys.front(); }
  /// Where the request was written.
  const rib::Location& Loc() const { return keys.front()->loc; }
  /// True when the geometry itself has motion keys.
  bool IsDeforming() const { return keys.size() > 1; }
};

/// Requests of one kind that a world block's render parses but does not
/// render (a primitive family not implemented yet, motion blur, ...).
struct NotRendered {
  std::string what;      ///< the request name: "NuPatch", "MotionBegin", ...
  int count = 0;         ///< how many of them the world block had
  rib::Location first;   ///< where the first was read
  std::string rendered;  ///< what is rendered instead, or "" (nothing)
  /// A request of a later RenderMan release: the Context warned at the
  /// first, so WorldEnd does not warn again.
  bool laterRelease = false;

  /// "NuPatch is not rendered yet; 12 skipped", with what renders instead.
  std::string Message() const;
};

/// A finished world block.
struct Scene {
  Options options;     ///< the frame's options at WorldBegin
  SpaceTable spaces;   ///< camera (first key), projection, named coordinate systems
  MovingTransform cameraFromWorld;  ///< the camera, with motion keys if it moves
  std::vector<Light> lights;
  std::vector<Primitive> primitives;
  rib::Location worldBegin;  ///< where WorldBegin was read
  /// What the render skips, in the order first met; the Context has warned
  /// about each (one warning per request name).
  std::vector<NotRendered> notRendered;
};

/// Whether the renderer renders what requests of this kind ask for: false
/// for the geometry no primitive family makes (primitives::MakesPrimitive)
/// and Interior, Exterior, Deformation and Imager (their shaders never run);
/// true for every other request. A change that renders one of these makes
/// this say so, and the warning about it goes.
bool IsRendered(rib::RequestId id);

/// A few lines describing a scene (resolution, camera, counts of primitives
/// by kind, lights), for `--check` and logs.
std::string SceneSummary(const Scene& scene);

}  // namespace reyes

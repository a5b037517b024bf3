#pragma once
// reyes::Context: the graphics state. It implements every RI 3.2 request
// (rib/requests.def) as a rib::Target, keeps the option, attribute and
// transform stacks, and hands a finished Scene to a callback at WorldEnd.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "reyes/attributes.h"
#include "reyes/core/matrix4.h"
#include "reyes/core/moving_transform.h"
#include "reyes/options.h"
#include "reyes/scene.h"
#include "rib/request.h"

namespace reyes {

/// Settings of a Context that do not come from RIB.
struct ContextOptions {
  /// Per kind ("shader", "texture", ...): the search path until RIB sets one,
  /// and what `@` expands to in Option "searchpath".
  std::map<std::string, std::string, std::less<>> defaultSearchPaths;
  /// MakeTexture, MakeShadow and the like write their files (false: they
  /// are only checked, as `reyes --check` wants).
  bool makeTextures = true;
};

/// Receives each finished world block.
using SceneCallback = std::function<void(std::shared_ptr<const Scene>)>;

/// The graphics state: consumes requests, reports misuse to the sink.
class Context : public rib::Target {
 public:
  /// `onWorldEnd` (may be empty) receives each Scene; `sink` gets diagnostics.
  Context(rib::DiagnosticSink& sink, SceneCallback onWorldEnd, ContextOptions options = {});
  ~Context() override;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  /// Handles one request; misuse is reported to the sink, never thrown.
  void Handle(const rib::Request& request) override;

  /// The options now in force.
  const Options& CurrentOptions() const;
  /// The attributes now in force.
  const Attributes& CurrentAttributes() const;
  /// The current transform (camera from current space) with motion keys.
  const MovingTransform& CurrentTransform() const;
  /// The matrix from the named space to camera space as it stands now
  /// ("object"/"current" = the current transform), or nothing if unknown.
  std::optional<Matrix4> CameraFromSpace(std::string_view space) const;
  /// True between WorldBegin and WorldEnd.
  bool InWorld() const;
  /// Open Frame/World/Attribute/Transform/Solid blocks.
  int BlockDepth() const;
  /// At the end of the stream: reports what it left open that nothing else
  /// closes (an IfBegin without IfEnd).
  void Finish();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reyes

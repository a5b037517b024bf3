#pragma once
// The Option, Attribute and Hider names the renderer reads
// (reyes/known_options.def); everything else is ignored with a warning.

#include <string_view>

#include "rib/request.h"

namespace reyes {

/// True when the renderer reads something of Option/Attribute `category`
/// (for Hider: the hider called `category`); `request` is Option, Attribute
/// or Hider.
bool IsKnownCategory(rib::RequestId request, std::string_view category);
/// True when the renderer reads parameter `name` of that category.
bool IsKnownParameter(rib::RequestId request, std::string_view category, std::string_view name);

}  // namespace reyes

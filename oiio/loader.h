#pragma once
// Opens the OpenImageIO module (oiio/module.h) on first use.

#include <string>

#include "oiio/module.h"

namespace reyes_oiio {

/// The module, opened by the first call from any thread and kept for the
/// life of the process. Null when it cannot be opened; then *error (when
/// given) names the file tried and says why, every call.
const Module* Load(std::string* error = nullptr);

/// True once Load has opened the module in this process (never opens it).
bool IsLoaded();

/// The file Load opens: $REYES_OIIO_MODULE when set and not empty, else
/// the module beside the running executable when it is there, else the one
/// of an installed tree (BIN/../lib/reyes) when it is there, else the one
/// the build wrote.
std::string ModulePath();

}  // namespace reyes_oiio

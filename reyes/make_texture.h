#pragma once
// The RI requests that make texture files: MakeTexture,
// MakeLatLongEnvironment, MakeCubeFaceEnvironment and MakeShadow.

#include "rib/request.h"

namespace reyes {

/// Makes the file a Make* request asks for, at once; a failure (unreadable
/// input, unknown wrap mode or filter, a depth image without matrices) is an
/// error at the request's location and leaves no output file behind.
void MakeTextureRequest(const rib::Request& request, rib::DiagnosticSink& sink);

}  // namespace reyes

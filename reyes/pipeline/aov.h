#pragma once
// Arbitrary output variables (AOVs): typing the AOVs that Display modes
// name, and gathering their per-vertex values after shading.
//
// Naming. Every comma-separated item of a Display mode that is not a letter
// mode (rgb, rgba, rgbz, rgbaz, a, z, az) names an AOV. Its type comes from,
// first match wins: an inline declaration in the item ("varying color
// diffuse", "color diffuse"); a DisplayChannel of that name; a Declare in
// force at the Display; the standard globals (P E: point; N Ng: normal;
// I dPdu dPdv: vector; Ci Oi Cs Os: color; s t u v du dv time: float); an
// output parameter of that name of a surface, atmosphere or displacement
// shader the scene binds. Anything else (or an array, string or matrix
// type) refuses the display with an error naming the item. An AOV named by
// several displays is computed once and must have one type.
//
// Values. Only the AOVs some display names are gathered (none: nothing
// extra is diced or copied). After the surface and atmosphere ran, an AOV
// takes, first match wins: an output parameter of that name of the
// atmosphere, the surface, the displacement shader; the global as the
// shaders left it; the global as diced (primitives without shaders, and
// globals no shader touched). Ci and Oi are the grid's final colour and
// opacity. A primitive that has none of these leaves the AOV at 0, as does
// every sample no surface covers. Points, vectors and normals are in camera
// ("current") space, the space the shaders compute in; they are not
// normalised. No display parameter changes the space: a shader that wants
// another one writes an output variable (transform("world", P)).
//
// Compositing (hider/bucket.h): an AOV is composited like Ci, weighted by
// opacity: each visible point adds value * (its mean opacity) * (the
// transparency in front of it), so an opaque surface gives its value, a
// half-transparent one over nothing half of it, and the pixel filter then
// weights by coverage as for alpha. (So the "Ci" AOV of a transparent
// surface is Ci * alpha, not Ci: use rgb for the composited colour.)

#include <functional>
#include <string>
#include <vector>

#include "hider/frame.h"
#include "hider/shaded_grid.h"
#include "reyes/core/grid.h"
#include "reyes/options.h"

namespace reyes {

class GridShader;
struct PrimitiveShading;

/// Finds the type ("float", "color", "point", "vector", "normal") of an
/// output parameter called name of some shader the scene binds; "" if none.
using OutputTypeLookup = std::function<std::string(const std::string& name)>;

/// Rewrites the mode of d for the hider (inline declarations dropped, bare
/// names kept) and adds the AOVs it names to *aovs (once each). Throws
/// std::invalid_argument naming an item it cannot type, or one typed
/// differently by another display.
std::string ResolveDisplayMode(const Display& d, const Options& options,
                               const OutputTypeLookup& lookup,
                               std::vector<hider::AovChannel>* aovs);

/// The type name hider::AovChannel uses for a shader type, "" when an AOV cannot have it.
std::string AovTypeName(int slvmBaseType, int arrayLen);

/// Adds to fields the diced globals the AOVs read when no shader provides them.
void AddAovFields(const std::vector<hider::AovChannel>& aovs, GridFields& fields);

/// Gathers every AOV of aovs into out (already holding Ci/Oi and sized to
/// the grid): from the shaders that ran (shader non-null), else from the
/// diced grid. AOVs a primitive cannot provide are left out (the hider
/// counts them as 0).
void GatherAovs(const std::vector<hider::AovChannel>& aovs, const Grid& grid, GridShader* shader,
                const PrimitiveShading& shading, bool perspective, hider::ShadedGridStorage& out);

}  // namespace reyes

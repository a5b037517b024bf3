#pragma once
// Benchmark scenes too big to commit, written at bench time: plastic spheres
// on a lattice (any count), a heightfield of triangles (any count), hair
// curves and particle clouds (any count).

#include <cstdio>

namespace speedbench {

/// `count` plastic spheres on a square lattice filling a 4:3 frame, under an
/// ambient, a distant and a point light. Format 640 480, PixelSamples 4 4,
/// ShadingRate 1, each on its own line before WorldBegin.
bool WriteSpheresRib(int count, std::FILE* out);

/// A rolling heightfield made of at least `triangles` triangles (one
/// PointsPolygons), plastic, seen from above at an angle.
bool WriteTriangleMeshRib(long triangles, std::FILE* out);

/// The same rolling heightfield as a Catmull-Clark SubdivisionMesh of at
/// least `faces` quads whose outer ring of faces are holes, or (asPatchMesh)
/// the uniform bicubic B-spline PatchMesh of the same control points: the
/// same surface (Catmull-Clark is the B-spline on a regular grid's interior).
bool WriteSubdivisionFieldRib(long faces, bool asPatchMesh, std::FILE* out);

/// A toy figure of revolution (body, head, hat with a creased brim) as a
/// Catmull-Clark SubdivisionMesh of quads with 12-gon caps, facevarying st
/// with a seam where the revolution closes, painted by
/// scenes/bench/shaders/figurine.sl.
bool WriteFigurineRib(std::FILE* out);

/// `count` hairs on a head: cubic Bezier Curves (4 vertices each, one
/// request) rooted over the upper half of a sphere, drooping, tapering from
/// about 0.3 to 0.08 pixel wide ("width" per segment end), a uniform Cs per
/// hair, plastic. Same header as the spheres (640x480, PixelSamples 4 4).
bool WriteHairRib(long count, std::FILE* out);

/// `count` particles in a ball-shaped cloud (one Points request), each
/// about a pixel wide ("constantwidth"), a varying Cs per particle, plastic.
bool WritePointsRib(long count, std::FILE* out);
/// Trimmed NURBS: three rational NuPatch spheres with round holes and three
/// bicubic NuPatch sheets (non-uniform knots) with lattices of circular
/// holes, plastic, Attribute "trimcurve" "sense" "outside".
bool WriteNurbsRib(std::FILE* out);

}  // namespace speedbench

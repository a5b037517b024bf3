#pragma once
// Benchmark scenes too big to commit, written at bench time: plastic spheres
// on a lattice (any count) and a heightfield of triangles (any count).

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

/// Trimmed NURBS: three rational NuPatch spheres with round holes and three
/// bicubic NuPatch sheets (non-uniform knots) with lattices of circular
/// holes, plastic, Attribute "trimcurve" "sense" "outside".
bool WriteNurbsRib(std::FILE* out);

}  // namespace speedbench

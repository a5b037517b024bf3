#include "primitives/primitive.h"

#include "primitives/basis.h"
#include "primitives/curves.h"
#include "primitives/nurbs.h"
#include "primitives/patches.h"
#include "primitives/points.h"
#include "primitives/polygons.h"
#include "primitives/quadrics.h"
#include "primitives/subdivision.h"

namespace primitives {

PrimitiveSetup::PrimitiveSetup() : uBasis(BezierBasisMatrix()), vBasis(BezierBasisMatrix()) {}

namespace {

using CreateFn = std::unique_ptr<Primitive> (*)(const rib::Request&, const PrimitiveSetup&,
                                                rib::DiagnosticSink&);

/// Each request that makes a primitive, with the family that makes it: the
/// one list of what the renderer renders (a request missing here is parsed
/// and reported as not rendered).
struct Family {
  rib::RequestId request;
  CreateFn create;
};

constexpr Family kFamilies[] = {
    {rib::RequestId::Sphere, &Sphere::Create},
    {rib::RequestId::Cone, &Cone::Create},
    {rib::RequestId::Cylinder, &Cylinder::Create},
    {rib::RequestId::Hyperboloid, &Hyperboloid::Create},
    {rib::RequestId::Paraboloid, &Paraboloid::Create},
    {rib::RequestId::Disk, &Disk::Create},
    {rib::RequestId::Torus, &Torus::Create},
    {rib::RequestId::Patch, &Patch::Create},
    {rib::RequestId::PatchMesh, &PatchMesh::Create},
    {rib::RequestId::NuPatch, &NuPatch::Create},
    {rib::RequestId::Polygon, &Polygon::Create},
    {rib::RequestId::GeneralPolygon, &GeneralPolygon::Create},
    {rib::RequestId::PointsPolygons, &PointsPolygons::Create},
    {rib::RequestId::PointsGeneralPolygons, &PointsGeneralPolygons::Create},
    {rib::RequestId::SubdivisionMesh, &SubdivisionMesh::Create},
    {rib::RequestId::HierarchicalSubdivisionMesh, &SubdivisionMesh::Create},
    {rib::RequestId::Points, &Points::Create},
    {rib::RequestId::Curves, &Curves::Create},
};

const Family* FindFamily(rib::RequestId id) {
  for (const Family& f : kFamilies)
    if (f.request == id) return &f;
  return nullptr;
}

}  // namespace

bool MakesPrimitive(rib::RequestId id) {
  return FindFamily(id) != nullptr;
}

std::unique_ptr<Primitive> CreatePrimitive(const rib::Request& request, const PrimitiveSetup& setup,
                                           rib::DiagnosticSink& sink) {
  const Family* family = FindFamily(request.id);
  return family ? family->create(request, setup, sink) : nullptr;
}

}  // namespace primitives

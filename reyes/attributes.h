#pragma once
// The attribute state of RI 3.2 (section 4.2): what every primitive freezes
// when it is declared. Shared as std::shared_ptr<const Attributes>; the
// Context copies on write.

#include <array>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "reyes/core/bound3.h"
#include "reyes/core/matrix4.h"
#include "reyes/core/trim_curves.h"
#include "reyes/core/space_table.h"
#include "reyes/core/vec.h"
#include "reyes/user_params.h"
#include "rib/request.h"

namespace reyes {

/// A shader with its parameters, as bound by Surface, LightSource, ...
struct ShaderBinding {
  std::string name;
  rib::ParamList params;
  Matrix4 cameraFromShader;  ///< "shader" space: the transform in force at the call
  rib::Location loc;
};

/// ShadingInterpolation.
enum class ShadingInterpolation { Constant, Smooth };

/// Handedness of a coordinate system or of the Orientation attribute.
enum class Handedness { Left, Right };

/// Basis: a 4x4 spline basis (row vectors, as RiBasis lists it) and its step.
struct Basis {
  std::string name = "bezier";  ///< the RI name, or "" for an explicit matrix
  Matrix4 matrix;               ///< the power basis (identity) until set
  int step = 3;
};

/// The standard bases of RI 3.2 (RiBezierBasis, ...); nullopt for an unknown name.
std::optional<Basis> StandardBasis(std::string_view name);
/// RiBezierBasis with step 3, the default of both directions.
Basis BezierBasis();


/// Attribute "displacementbound".
struct DisplacementBound {
  float sphere = 0.0f;
  std::string coordinateSystem = "object";
};

/// The attribute state.
struct Attributes {
  Color color{1.0f};    ///< Color
  Color opacity{1.0f};  ///< Opacity
  /// TextureCoordinates s1 t1 s2 t2 s3 t3 s4 t4.
  std::array<float, 8> textureCoordinates{0, 0, 1, 0, 0, 1, 1, 1};

  /// Shader bindings; null = none (the renderer substitutes its default surface).
  std::shared_ptr<const ShaderBinding> surface, displacement, atmosphere, interior, exterior,
      deformation;
  /// Indices into Scene::lights of the lights that illuminate (sorted).
  std::vector<int> lights;
  /// Index into Scene::lights of the area light this geometry emits for, or -1.
  int areaLight = -1;

  float shadingRate = 1.0f;  ///< ShadingRate, raster pixels per micropolygon
  ShadingInterpolation shadingInterpolation = ShadingInterpolation::Constant;
  bool matte = false;  ///< Matte
  int sides = 2;       ///< Sides (1 or 2)
  /// True when the current orientation differs from the handedness of the
  /// current coordinate system ("inside", or ReverseOrientation). Kept
  /// relative because RI 3.2 flips the orientation whenever the coordinate
  /// system's handedness flips; resolve it with OrientationOf().
  bool orientationReversed = false;

  std::optional<Bound3> bound;   ///< Bound, in object space
  std::optional<Bound3> detail;  ///< Detail, in object space
  /// DetailRange minvisible lowertransition uppertransition maxvisible.
  std::array<float, 4> detailRange{0.0f, 0.0f, std::numeric_limits<float>::infinity(),
                                   std::numeric_limits<float>::infinity()};
  /// GeometricApproximation type -> value ("flatness", "motionfactor", ...).
  std::map<std::string, float, std::less<>> geometricApproximation;

  Basis uBasis = BezierBasis();  ///< Basis (u direction)
  Basis vBasis = BezierBasis();  ///< Basis (v direction)
  std::shared_ptr<const TrimCurves> trimCurves;  ///< TrimCurve, or null
  std::string solidOperation;  ///< innermost SolidBegin operation, or ""
  /// ScopedCoordinateSystem names in force (scoped like any attribute), or null.
  std::shared_ptr<const NamedSpaces> scopedSpaces;

  UserParams user;  ///< generic Attribute storage

  /// Attribute "displacementbound" "sphere" / "coordinatesystem".
  DisplacementBound GetDisplacementBound() const;
  /// Attribute "identifier" "name", or "".
  std::string Identifier() const { return user.String("identifier", "name", ""); }
  /// Attribute "dice" "binary" (default false).
  bool DiceBinary() const { return user.Int("dice", "binary", 0) != 0; }
  /// How much coarser a motion-blurred primitive dices: its shading rate
  /// grows by this times its blur length over 16 pixels.
  /// GeometricApproximation "motionfactor", or PRMan's Attribute "dice"
  /// "motionfactor"; default 1 (0 turns it off).
  float MotionFactor() const {
    auto it = geometricApproximation.find("motionfactor");
    return user.Float("dice", "motionfactor", it != geometricApproximation.end() ? it->second : 1.0f);
  }
  /// The same for depth of field (GeometricApproximation "focusfactor",
  /// default 1): the shading rate is at least this times (D / 4)^2 for a
  /// circle of confusion of diameter D pixels (0 turns it off).
  float FocusFactor() const {
    auto it = geometricApproximation.find("focusfactor");
    return it != geometricApproximation.end() ? it->second : 1.0f;
  }
};

/// Handedness of a primitive's object space: camera space is left-handed, so
/// object space is left-handed when cameraFromObject preserves handedness.
Handedness HandednessOf(const Matrix4& cameraFromObject);
/// The primitive's orientation (lh or rh) given its object-to-camera transform.
Handedness OrientationOf(const Attributes& attributes, const Matrix4& cameraFromObject);
/// True when Ng = dPdu x dPdv computed from camera-space positions must be
/// negated to point to the primitive's outside: exactly when its orientation
/// is right-handed (camera space being left-handed).
bool FlipsCameraSpaceNormals(const Attributes& attributes, const Matrix4& cameraFromObject);

}  // namespace reyes

#pragma once
// Parameter declarations: parsing "uniform color" / "varying float[2]" and
// inline forms such as "uniform float Kd", and the global dictionary of
// declared tokens (RI 3.2 standard tokens plus common PRMan option tokens),
// which Declare extends.

#include <map>
#include <string>
#include <string_view>

#include "rib/request.h"

namespace rib {

/// Parses a declaration, optionally followed by a name ("uniform float Kd").
/// With `name` null, a trailing name is an error. The storage class defaults
/// to uniform. Returns false and sets `error` when the text is malformed.
/// The types of later releases are read as the type holding the same values
/// ("mpoint" as matrix, "bool" as integer, "shader" and "reference TYPE" as
/// string); then `note`, when given, says so for a warning.
bool ParseDeclaration(std::string_view text, Declaration* decl, std::string* name,
                      std::string* error, std::string* note = nullptr);

/// Converts a string that an older release gave to a parameter now declared
/// integer (legacy_values.def): Attribute "visibility" "transmission"
/// "opaque" is 1. False when no documented meaning exists.
bool ConvertLegacyValue(std::string_view request, std::string_view category,
                        std::string_view parameter, std::string_view value, int* converted);

/// The dictionary of declared parameter names. RI makes Declare global, so
/// one dictionary lives for the whole parse.
class Declarations {
 public:
  /// Starts with the predeclared standard tokens.
  Declarations();

  /// Declares (or redeclares) `name`; false with `error` set on a bad
  /// declaration. `note` as for ParseDeclaration.
  bool Declare(std::string_view name, std::string_view declaration, std::string* error,
               std::string* note = nullptr);
  /// The declaration of a bare name, or nullptr.
  const Declaration* Find(std::string_view name) const;
  /// Resolves a parameter token: an inline declaration ("uniform float Kd")
  /// or a declared bare name. Sets `decl` and the bare `name`; false with
  /// `error` set if the token is neither. When `undeclared` is given, it is
  /// set to whether the token is a bare name without a declaration (then
  /// `name` is set to it too). `note` as for ParseDeclaration (inline only).
  bool Resolve(std::string_view token, Declaration* decl, std::string* name, std::string* error,
               bool* undeclared = nullptr, std::string* note = nullptr) const;

 private:
  std::map<std::string, Declaration, std::less<>> table_;
};

}  // namespace rib

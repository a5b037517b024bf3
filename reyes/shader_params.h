#pragma once
// Shader parameters typed by the shader itself. `Surface "mydisp" "amount"
// [0.2]` names a parameter no Declare types; PRMan, and every exporter that
// writes RIB for it, types such a parameter from the shader's own parameter
// list. The parser keeps it untyped (rib::Parameter::declared false) and the
// graphics state types it here, from the shader found by name in the
// "shader" search path (NAME.slo first, else NAME.sl compiled). A Declare or
// an inline declaration still wins: only undeclared parameters are typed.

#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "rib/request.h"

namespace reyes {

/// A shader's parameters as RIB declarations ("uniform float", "varying
/// color", "uniform string[2]"), by name.
struct ShaderSignature {
  std::string path;  ///< the file it was read from, without its extension
  std::map<std::string, rib::Declaration, std::less<>> params;
};

/// Finds shaders by name in a search path and keeps their signatures, so
/// that each shader is read (or compiled) once per search path.
class ShaderSignatures {
 public:
  /// The signature of shader `name` found in `searchPath` (colon-separated;
  /// empty means "."), or nullptr with `error` set (not found, or its file
  /// does not load).
  std::shared_ptr<const ShaderSignature> Find(const std::string& name,
                                              const std::string& searchPath, std::string* error);

 private:
  struct Entry {
    std::shared_ptr<const ShaderSignature> signature;
    std::string error;
  };
  std::map<std::pair<std::string, std::string>, Entry> cache_;
};

/// What becomes of an undeclared parameter that cannot be typed (its shader
/// is not found, or has no parameter of that name).
enum class UntypedParameters {
  Drop,  ///< the renderer: dropped, with an error (no shader) or a warning (no such parameter)
  Keep,  ///< catrib: kept undeclared, with a warning that says why
};

/// The parameters of shader request `r` (rib::IsShaderRequest), each
/// undeclared one typed from the shader's declaration of it. A value that
/// does not fit that declaration (a string for a float, 2 numbers for a
/// color) is an error at the request's location and the parameter is
/// dropped; the other undeclared ones go as `untyped` says. Requests with no
/// undeclared parameter come back unchanged, without looking for the shader.
rib::ParamList TypeShaderParameters(const rib::Request& r, ShaderSignatures& signatures,
                                    const std::string& searchPath, rib::DiagnosticSink& sink,
                                    UntypedParameters untyped);

/// What `reyes --catrib` puts in front of the writer: types the undeclared
/// parameters of shader requests as the renderer would (following Option
/// "searchpath" "shader", scoped by frames), warns about each parameter it
/// must pass on undeclared (of Option, Attribute and Hider: once per name),
/// and hands every request to `next`.
class CatribTyping : public rib::Target {
 public:
  /// `defaultShaderPath` is the search path until RIB sets one and what "@" means.
  CatribTyping(rib::Target& next, rib::DiagnosticSink& sink, std::string defaultShaderPath);
  void Handle(const rib::Request& request) override;

 private:
  rib::Target& next_;
  rib::DiagnosticSink& sink_;
  std::string defaultPath_;
  std::vector<std::string> paths_;  ///< the shader search path, one entry per open frame
  ShaderSignatures signatures_;
  std::set<std::string> warned_;  ///< the warnings about undeclared Option/Attribute names
};

}  // namespace reyes

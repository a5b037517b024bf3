#pragma once
// The typed form of one RIB request, as the parser hands it to a Target.
// This header is the contract between the RIB front end and everything that
// consumes requests (the graphics state, the catrib writer, tests).

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace rib {

/// Identifies a request; generated from requests.def, then later_requests.def.
enum class RequestId : uint16_t {
#define RI_REQUEST(name, signature) name,
#define RI_LATER_REQUEST(name, signature, consequence) name,
#include "rib/requests.def"
#include "rib/later_requests.def"
#undef RI_LATER_REQUEST
#undef RI_REQUEST
  Count
};

/// The request's name as written in RIB.
std::string_view RequestName(RequestId id);
/// The positional-argument signature of requests.def.
std::string_view RequestSignature(RequestId id);
/// Looks a request up by its RIB name; false if there is none of that name.
bool FindRequest(std::string_view name, RequestId* id);
/// A request of a RenderMan release after RI 3.2 that the renderer parses
/// and skips (later_requests.def).
bool IsLaterRelease(RequestId id);
/// What a render does without a later-release request ("surfaces keep their
/// Surface shader"); empty for the others.
std::string_view LaterReleaseConsequence(RequestId id);
/// The requests that bind a shader by name (Surface, Displacement, LightSource,
/// AreaLightSource, Atmosphere, Interior, Exterior, Imager): the shader's own
/// parameter list types their undeclared parameters.
bool IsShaderRequest(RequestId id);
/// The requests whose undeclared parameters the parser keeps, untyped, for
/// the target to type or to ignore: the shader requests, and Option,
/// Attribute and Hider (whose names only the renderer knows: RI 3.2 says an
/// implementation ignores those it does not recognise). Any other request's
/// undeclared parameter is an error.
bool KeepsUndeclaredParameters(RequestId id);

/// Where something was read: the file (shared by all its locations) and line.
struct Location {
  std::shared_ptr<const std::string> file;
  int line = 0;
  std::string FileName() const { return file ? *file : std::string("<unknown>"); }
};

/// Storage class of a parameter (RI 3.2 section 5 / primitive variables).
enum class StorageClass : uint8_t { Constant, Uniform, Varying, Vertex, FaceVarying, FaceVertex };
/// Data type of a parameter.
enum class DataType : uint8_t { Float, Integer, String, Point, Vector, Normal, Color, HPoint, Matrix };

/// A parameter's declaration: "uniform color", "varying float[2]", ...
struct Declaration {
  StorageClass storage = StorageClass::Uniform;
  DataType type = DataType::Float;
  int arraySize = 1;      ///< 1 for a scalar; n for "type[n]"
  bool isArray = false;   ///< written with [n], even when n is 1
  int colorSamples = 3;   ///< components of a color (ColorSamples)

  /// Number of scalar components of one element (3 for point, 16 for matrix, ...).
  int ComponentsPerElement() const;
  /// Scalars per item of the storage class: ComponentsPerElement() * arraySize.
  int ValuesPerItem() const { return ComponentsPerElement() * arraySize; }
  /// Canonical text, e.g. "varying float[2]"; parses back with ParseDeclaration.
  std::string ToString() const;
};

/// One value of a parameter list, with its resolved declaration.
struct Parameter {
  std::string name;          ///< the bare token, e.g. "Kd" (without inline type)
  Declaration decl;
  /// False for a name with no declaration on a request that keeps such
  /// parameters (KeepsUndeclaredParameters): decl is then only "uniform
  /// float" (numbers) or "uniform string" (strings), holding the values as
  /// written, and the target types the parameter or ignores it.
  bool declared = true;
  std::vector<float> floats;        ///< float-based types
  std::vector<int> ints;            ///< integer
  std::vector<std::string> strings; ///< string

  /// Number of scalar values held, whatever the type.
  size_t ValueCount() const;
};

using ParamList = std::vector<Parameter>;

/// One positional argument.
struct Arg {
  enum class Kind : uint8_t { Float, Int, String, FloatArray, IntArray, StringArray };
  Kind kind = Kind::Float;
  std::vector<float> floats;
  std::vector<int> ints;
  std::vector<std::string> strings;

  bool IsArray() const { return kind >= Kind::FloatArray; }
};

/// A request with its positional arguments and parameter list.
struct Request {
  RequestId id = RequestId::Count;
  Location loc;
  std::vector<Arg> args;
  ParamList params;

  /// Accessors for positional arguments; index must be < args.size().
  float F(size_t i) const { return args[i].floats.empty() ? 0.0f : args[i].floats[0]; }
  int I(size_t i) const { return args[i].ints.empty() ? 0 : args[i].ints[0]; }
  const std::string& S(size_t i) const { return args[i].strings[0]; }
  /// Finds a parameter by bare name, or nullptr.
  const Parameter* Find(std::string_view name) const;
};

/// Severity of a diagnostic.
enum class Severity : uint8_t { Warning, Error };

/// Receives diagnostics and counts them. Subclasses decide where they go.
class DiagnosticSink {
 public:
  virtual ~DiagnosticSink() = default;
  void Error(const Location& loc, const std::string& message) {
    ++errors_;
    Report(Severity::Error, loc, message);
  }
  void Warning(const Location& loc, const std::string& message) {
    ++warnings_;
    Report(Severity::Warning, loc, message);
  }
  int ErrorCount() const { return errors_; }
  int WarningCount() const { return warnings_; }

 protected:
  virtual void Report(Severity severity, const Location& loc, const std::string& message) = 0;

 private:
  int errors_ = 0;
  int warnings_ = 0;
};

/// Writes "file:line: error: message" (or "warning:") lines to stderr.
class StderrSink : public DiagnosticSink {
 public:
  explicit StderrSink(bool quietWarnings = false) : quietWarnings_(quietWarnings) {}

 protected:
  void Report(Severity severity, const Location& loc, const std::string& message) override;

 private:
  bool quietWarnings_;
};

/// Keeps diagnostics as formatted lines; for tests.
class CollectingSink : public DiagnosticSink {
 public:
  std::vector<std::string> lines;

 protected:
  void Report(Severity severity, const Location& loc, const std::string& message) override;
};

/// "file:line: error: message", the one format every diagnostic uses.
std::string FormatDiagnostic(Severity severity, const Location& loc, const std::string& message);

/// What consumes parsed requests: the graphics state, the catrib writer, ...
class Target {
 public:
  virtual ~Target() = default;
  /// Handles one well-formed request. A target reports its own semantic errors
  /// (unbalanced AttributeEnd, unknown coordinate system...) to the sink.
  virtual void Handle(const Request& request) = 0;
};

}  // namespace rib

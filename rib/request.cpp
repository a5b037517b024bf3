#include "rib/request.h"

#include <array>
#include <cstdio>

namespace rib {
namespace {

struct RequestInfo {
  std::string_view name;
  std::string_view signature;
  bool later = false;              ///< a row of later_requests.def
  std::string_view consequence;    ///< what the render does without it
};

constexpr std::array<RequestInfo, static_cast<size_t>(RequestId::Count)> kRequests = {{
#define RI_REQUEST(name, signature) {#name, signature, false, ""},
#define RI_LATER_REQUEST(name, signature, consequence) {#name, signature, true, consequence},
#include "rib/requests.def"
#include "rib/later_requests.def"
#undef RI_LATER_REQUEST
#undef RI_REQUEST
}};

}  // namespace

std::string_view RequestName(RequestId id) { return kRequests[static_cast<size_t>(id)].name; }

std::string_view RequestSignature(RequestId id) {
  return kRequests[static_cast<size_t>(id)].signature;
}

bool FindRequest(std::string_view name, RequestId* id) {
  for (size_t i = 0; i < kRequests.size(); ++i) {
    if (kRequests[i].name == name) {
      *id = static_cast<RequestId>(i);
      return true;
    }
  }
  return false;
}

bool IsLaterRelease(RequestId id) {
  return id < RequestId::Count && kRequests[static_cast<size_t>(id)].later;
}

std::string_view LaterReleaseConsequence(RequestId id) {
  return IsLaterRelease(id) ? kRequests[static_cast<size_t>(id)].consequence : std::string_view();
}

bool IsShaderRequest(RequestId id) {
  switch (id) {
    case RequestId::Surface:
    case RequestId::Displacement:
    case RequestId::LightSource:
    case RequestId::AreaLightSource:
    case RequestId::Atmosphere:
    case RequestId::Interior:
    case RequestId::Exterior:
    case RequestId::Imager: return true;
    default: return false;
  }
}

bool KeepsUndeclaredParameters(RequestId id) {
  return IsShaderRequest(id) || id == RequestId::Option || id == RequestId::Attribute ||
         id == RequestId::Hider;
}

const Parameter* Request::Find(std::string_view name) const {
  for (const Parameter& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

size_t Parameter::ValueCount() const {
  switch (decl.type) {
    case DataType::Integer: return ints.size();
    case DataType::String: return strings.size();
    default: return floats.size();
  }
}

int Declaration::ComponentsPerElement() const {
  switch (type) {
    case DataType::Float:
    case DataType::Integer:
    case DataType::String: return 1;
    case DataType::Point:
    case DataType::Vector:
    case DataType::Normal: return 3;
    case DataType::Color: return colorSamples;
    case DataType::HPoint: return 4;
    case DataType::Matrix: return 16;
  }
  return 1;
}

std::string Declaration::ToString() const {
  static constexpr std::string_view kStorage[] = {"constant", "uniform",     "varying",
                                                  "vertex",   "facevarying", "facevertex"};
  static constexpr std::string_view kType[] = {"float",  "integer", "string",
                                               "point",  "vector",  "normal",
                                               "color",  "hpoint",  "matrix"};
  std::string s(kStorage[static_cast<int>(storage)]);
  s += ' ';
  s += kType[static_cast<int>(type)];
  if (isArray || arraySize != 1) s += "[" + std::to_string(arraySize) + "]";
  return s;
}

std::string FormatDiagnostic(Severity severity, const Location& loc, const std::string& message) {
  return loc.FileName() + ":" + std::to_string(loc.line) +
         (severity == Severity::Error ? ": error: " : ": warning: ") + message;
}

void StderrSink::Report(Severity severity, const Location& loc, const std::string& message) {
  if (severity == Severity::Warning && quietWarnings_) return;
  std::fprintf(stderr, "%s\n", FormatDiagnostic(severity, loc, message).c_str());
}

void CollectingSink::Report(Severity severity, const Location& loc, const std::string& message) {
  lines.push_back(FormatDiagnostic(severity, loc, message));
}

}  // namespace rib

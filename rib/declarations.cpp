#include "rib/declarations.h"

#include <charconv>

namespace rib {
namespace {

inline bool IsBlank(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// Splits the next word off `text`: a run of non-blank characters, or a
// bracket group "[n]" as its own word.
std::string_view NextWord(std::string_view& text) {
  size_t i = 0;
  while (i < text.size() && IsBlank(text[i])) ++i;
  text.remove_prefix(i);
  if (text.empty()) return {};
  size_t n = 0;
  if (text[0] == '[') {
    while (n < text.size() && text[n] != ']') ++n;
    if (n < text.size()) ++n;
  } else {
    while (n < text.size() && !IsBlank(text[n]) && text[n] != '[') ++n;
  }
  std::string_view word = text.substr(0, n);
  text.remove_prefix(n);
  return word;
}

bool ParseStorage(std::string_view w, StorageClass* s) {
  if (w == "constant")
    *s = StorageClass::Constant;
  else if (w == "uniform")
    *s = StorageClass::Uniform;
  else if (w == "varying")
    *s = StorageClass::Varying;
  else if (w == "vertex")
    *s = StorageClass::Vertex;
  else if (w == "facevarying")
    *s = StorageClass::FaceVarying;
  else if (w == "facevertex")
    *s = StorageClass::FaceVertex;
  else
    return false;
  return true;
}

// The types of later releases, each read as the type of this renderer that
// holds the same values, with the note a warning gives.
struct LaterType {
  std::string_view name;
  DataType type;
  std::string_view note;
};
constexpr LaterType kLaterTypes[] = {
    {"mpoint", DataType::Matrix, "the type \"mpoint\" (a Blobby element's matrix) is read as a matrix"},
    {"bool", DataType::Integer, "the type \"bool\" is read as an integer"},
    {"shader", DataType::String, "the type \"shader\" (a co-shader) is read as a string, its handle"},
};

bool ParseType(std::string_view w, DataType* t, std::string* note) {
  for (const LaterType& later : kLaterTypes)
    if (w == later.name) {
      *t = later.type;
      if (note) *note = later.note;
      return true;
    }
  if (w == "float")
    *t = DataType::Float;
  else if (w == "integer" || w == "int")
    *t = DataType::Integer;
  else if (w == "string")
    *t = DataType::String;
  else if (w == "point")
    *t = DataType::Point;
  else if (w == "vector")
    *t = DataType::Vector;
  else if (w == "normal")
    *t = DataType::Normal;
  else if (w == "color")
    *t = DataType::Color;
  else if (w == "hpoint")
    *t = DataType::HPoint;
  else if (w == "matrix")
    *t = DataType::Matrix;
  else
    return false;
  return true;
}

bool IsValidName(std::string_view w) {
  if (w.empty()) return false;
  for (char c : w)
    if (c == '[' || c == ']' || c == '"' || static_cast<unsigned char>(c) < 0x20) return false;
  return true;
}

struct Predeclared {
  const char* name;
  const char* decl;
};

// RI 3.2 standard variables and shader parameters, plus the option,
// attribute, display and hider tokens common in PRMan-era RIB files.
constexpr Predeclared kPredeclared[] = {
    // Geometric primitive variables.
    {"P", "vertex point"},
    {"Pz", "vertex float"},
    {"Pw", "vertex hpoint"},
    {"N", "varying normal"},
    {"Np", "uniform normal"},
    {"Cs", "varying color"},
    {"Os", "varying color"},
    {"s", "varying float"},
    {"t", "varying float"},
    {"st", "varying float[2]"},
    {"u", "varying float"},
    {"v", "varying float"},
    {"width", "varying float"},
    {"constantwidth", "constant float"},
    // Projection and camera.
    {"fov", "uniform float"},
    // Standard shader parameters.
    {"Ka", "uniform float"},
    {"Kd", "uniform float"},
    {"Ks", "uniform float"},
    {"Kr", "uniform float"},
    {"Km", "uniform float"},
    {"roughness", "uniform float"},
    {"specularcolor", "uniform color"},
    {"intensity", "uniform float"},
    {"lightcolor", "uniform color"},
    {"from", "uniform point"},
    {"to", "uniform point"},
    {"coneangle", "uniform float"},
    {"conedeltaangle", "uniform float"},
    {"beamdistribution", "uniform float"},
    {"texturename", "uniform string"},
    {"amplitude", "uniform float"},
    {"background", "uniform color"},
    {"distance", "uniform float"},
    {"mindistance", "uniform float"},
    {"maxdistance", "uniform float"},
    {"shadowname", "uniform string"},
    {"mapname", "uniform string"},
    {"samples", "uniform float"},
    {"blur", "uniform float"},
    {"bias", "uniform float"},
    // Attribute "displacementbound", "identifier", "dice", "cull", "trimcurve", "visibility".
    {"sphere", "uniform float"},
    {"coordinatesystem", "uniform string"},
    {"name", "uniform string"},
    {"binary", "uniform integer"},
    {"motionfactor", "uniform float"},
    // Option "shutter".
    {"offset", "uniform float"},
    {"rasterorient", "uniform integer"},
    {"hidden", "uniform integer"},
    {"backfacing", "uniform integer"},
    {"sense", "uniform string"},
    {"camera", "uniform integer"},
    {"trace", "uniform integer"},
    {"transmission", "uniform integer"},
    {"diffuse", "uniform integer"},
    {"specular", "uniform integer"},
    {"photon", "uniform integer"},
    {"enable", "uniform integer"},
    {"strategy", "uniform string"},
    // Option "searchpath".
    {"shader", "uniform string"},
    {"texture", "uniform string"},
    {"archive", "uniform string"},
    {"display", "uniform string"},
    {"procedural", "uniform string"},
    {"resource", "uniform string"},
    // Option "limits", "trace", "statistics", "render", "hider".
    {"bucketsize", "uniform integer[2]"},
    {"gridsize", "uniform integer"},
    {"texturememory", "uniform integer"},
    {"eyesplits", "uniform integer"},
    {"othreshold", "uniform color"},
    {"zthreshold", "uniform color"},
    {"maxdepth", "uniform integer"},
    {"displacements", "uniform integer"},
    {"samplemotion", "uniform integer"},
    {"endofframe", "uniform integer"},
    {"filename", "uniform string"},
    {"bucketorder", "uniform string"},
    {"jitter", "uniform integer"},
    {"depthfilter", "uniform string"},
    // Display parameters.
    {"origin", "uniform integer[2]"},
    {"resolution", "uniform integer[2]"},
    {"quantize", "uniform float[4]"},
    {"dither", "uniform float"},
    {"type", "uniform string"},
    {"compression", "uniform string"},
    {"exposure", "uniform float[2]"},
    {"filter", "uniform string"},
    {"filterwidth", "uniform float[2]"},
};

}  // namespace

bool ParseDeclaration(std::string_view text, Declaration* decl, std::string* name,
                      std::string* error, std::string* note) {
  Declaration d;
  std::string_view rest = text;
  std::string_view word = NextWord(rest);
  if (word.empty()) {
    *error = "empty declaration";
    return false;
  }
  if (ParseStorage(word, &d.storage)) word = NextWord(rest);
  if (word == "reference") {
    // RIS: "reference color Kd" connects Kd to a pattern's output, written as
    // the string "pattern:output".
    word = NextWord(rest);
    DataType referenced;
    if (!ParseType(word, &referenced, nullptr)) {
      *error = word.empty() ? "declaration has no type" : "unknown type '" + std::string(word) + "'";
      return false;
    }
    d.type = DataType::String;
    if (note)
      *note = "the type \"reference " + std::string(word) +
              "\" (a connection to a pattern's output) is read as a string";
  } else if (!ParseType(word, &d.type, note)) {
    *error = word.empty() ? "declaration has no type" : "unknown type '" + std::string(word) + "'";
    return false;
  }
  word = NextWord(rest);
  if (!word.empty() && word[0] == '[') {
    std::string_view digits = word.substr(1);
    if (digits.empty() || digits.back() != ']') {
      *error = "unterminated array size";
      return false;
    }
    digits.remove_suffix(1);
    while (!digits.empty() && IsBlank(digits.front())) digits.remove_prefix(1);
    while (!digits.empty() && IsBlank(digits.back())) digits.remove_suffix(1);
    int n = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() || n <= 0 ||
        n > (1 << 20)) {
      *error = "bad array size '" + std::string(word) + "'";
      return false;
    }
    d.arraySize = n;
    d.isArray = true;
    word = NextWord(rest);
  }
  if (!word.empty()) {
    if (!name) {
      *error = "unexpected '" + std::string(word) + "'";
      return false;
    }
    if (!IsValidName(word)) {
      *error = "bad parameter name '" + std::string(word) + "'";
      return false;
    }
    std::string_view more = NextWord(rest);
    if (!more.empty()) {
      *error = "unexpected '" + std::string(more) + "'";
      return false;
    }
    *name = std::string(word);
  } else if (name) {
    *error = "declaration has no name";
    return false;
  }
  *decl = d;
  return true;
}

bool ConvertLegacyValue(std::string_view request, std::string_view category,
                        std::string_view parameter, std::string_view value, int* converted) {
  struct Row {
    std::string_view request, category, parameter, value;
    int converted;
  };
  static constexpr Row kRows[] = {
#define LEGACY_VALUE(request, category, parameter, value, converted) \
  {#request, category, parameter, value, converted},
#include "rib/legacy_values.def"
#undef LEGACY_VALUE
  };
  for (const Row& row : kRows)
    if (row.request == request && row.category == category && row.parameter == parameter &&
        row.value == value) {
      *converted = row.converted;
      return true;
    }
  return false;
}

Declarations::Declarations() {
  // Parse the standard table once; each dictionary starts as a copy of it.
  static const std::map<std::string, Declaration, std::less<>> standard = [] {
    std::map<std::string, Declaration, std::less<>> table;
    for (const Predeclared& p : kPredeclared) {
      Declaration d;
      std::string error;
      if (ParseDeclaration(p.decl, &d, nullptr, &error, nullptr)) table.emplace(p.name, d);
    }
    return table;
  }();
  table_ = standard;
}

bool Declarations::Declare(std::string_view name, std::string_view declaration,
                           std::string* error, std::string* note) {
  std::string_view trimmed = name;
  while (!trimmed.empty() && IsBlank(trimmed.front())) trimmed.remove_prefix(1);
  while (!trimmed.empty() && IsBlank(trimmed.back())) trimmed.remove_suffix(1);
  if (!IsValidName(trimmed) || trimmed.find_first_of(" \t") != std::string_view::npos) {
    *error = "bad name '" + std::string(name) + "'";
    return false;
  }
  Declaration d;
  if (!ParseDeclaration(declaration, &d, nullptr, error, note)) return false;
  auto it = table_.find(trimmed);
  if (it == table_.end()) {
    table_.emplace(std::string(trimmed), d);
  } else {
    it->second = d;
  }
  return true;
}

const Declaration* Declarations::Find(std::string_view name) const {
  auto it = table_.find(name);
  return it == table_.end() ? nullptr : &it->second;
}

bool Declarations::Resolve(std::string_view token, Declaration* decl, std::string* name,
                           std::string* error, bool* undeclared, std::string* note) const {
  if (undeclared) *undeclared = false;
  bool inlineDecl = false;
  for (char c : token)
    if (IsBlank(c)) {
      inlineDecl = true;
      break;
    }
  if (inlineDecl) {
    // Tolerate surrounding blanks around a bare name ("Kd ").
    std::string_view trimmed = token;
    while (!trimmed.empty() && IsBlank(trimmed.front())) trimmed.remove_prefix(1);
    while (!trimmed.empty() && IsBlank(trimmed.back())) trimmed.remove_suffix(1);
    bool stillInline = false;
    for (char c : trimmed)
      if (IsBlank(c) || c == '[') stillInline = true;
    if (!stillInline)
      token = trimmed;
    else
      return ParseDeclaration(trimmed, decl, name, error, note);
  }
  const Declaration* d = Find(token);
  if (!d) {
    *error = "undeclared parameter '" + std::string(token) + "'";
    if (undeclared && IsValidName(token)) {
      *undeclared = true;
      name->assign(token.data(), token.size());
    }
    return false;
  }
  *decl = *d;
  name->assign(token.data(), token.size());
  return true;
}

}  // namespace rib

#include "reyes/shader_params.h"

#include "rib/searchpath.h"
#include "slvm/compiler/find_shader.h"

namespace reyes {
namespace {

using rib::DataType;

/// The RIB declaration of an SL parameter type; false for a type RIB cannot
/// give a value (none such today, but the switch says so).
bool ToDeclaration(const slvm::Register& reg, rib::Declaration* d) {
  switch (reg.type.base) {
    case slvm::BaseType::Float:
      d->type = DataType::Float;
      break;
    case slvm::BaseType::Color:
      d->type = DataType::Color;
      break;
    case slvm::BaseType::Point:
      d->type = DataType::Point;
      break;
    case slvm::BaseType::Vector:
      d->type = DataType::Vector;
      break;
    case slvm::BaseType::Normal:
      d->type = DataType::Normal;
      break;
    case slvm::BaseType::Matrix:
      d->type = DataType::Matrix;
      break;
    case slvm::BaseType::String:
      d->type = DataType::String;
      break;
    default:
      return false;
  }
  d->storage = reg.varying ? rib::StorageClass::Varying : rib::StorageClass::Uniform;
  d->colorSamples = 3;  // an SL color is three floats
  if (reg.type.arrayLen > 0) {
    d->isArray = true;
    d->arraySize = reg.type.arrayLen;
  }
  return true;
}

std::string Quoted(const std::string& name) {
  return "'" + name + "'";
}

/// "'a'" or "'a', 'b'", with "parameter" or "parameters" before it.
std::string ParameterNames(const std::vector<std::string>& names) {
  std::string s = names.size() == 1 ? "parameter " : "parameters ";
  for (size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + Quoted(names[i]);
  return s;
}

/// Types p (undeclared: floats or strings as written) with the shader's
/// declaration d; false with `error` set when the value does not fit.
bool Retype(const rib::Parameter& p, const rib::Declaration& d, const std::string& shader,
            rib::Parameter* out, std::string* error) {
  std::string where =
      "parameter " + Quoted(p.name) + " is \"" + d.ToString() + "\" in shader \"" + shader + "\"";
  bool wantsStrings = d.type == DataType::String;
  bool hasStrings = p.decl.type == DataType::String;
  if (wantsStrings != hasStrings) {
    *error = where + " but is given " + (hasStrings ? "a string" : "a number");
    return false;
  }
  size_t got = hasStrings ? p.strings.size() : p.floats.size();
  size_t need = static_cast<size_t>(d.ValuesPerItem());
  if (got != need) {
    *error = where + ", which needs " + std::to_string(need) + " value" + (need == 1 ? "" : "s") +
             ", not " + std::to_string(got);
    return false;
  }
  *out = p;
  out->decl = d;
  out->declared = true;
  return true;
}

}  // namespace

std::shared_ptr<const ShaderSignature> ShaderSignatures::Find(const std::string& name,
                                                              const std::string& searchPath,
                                                              std::string* error) {
  auto key = std::make_pair(searchPath, name);
  auto it = cache_.find(key);
  if (it == cache_.end()) {
    Entry e;
    std::vector<std::string> dirs = rib::SplitSearchPath(searchPath);
    if (dirs.empty()) dirs.push_back(".");
    slvm::Program prog;
    auto sig = std::make_shared<ShaderSignature>();
    if (slvm::compiler::FindShader(name, dirs, prog, &sig->path, &e.error)) {
      for (const slvm::Parameter& p : prog.parameters) {
        if (p.reg < 0 || static_cast<size_t>(p.reg) >= prog.registers.size()) continue;
        const slvm::Register& reg = prog.registers[static_cast<size_t>(p.reg)];
        rib::Declaration d;
        if (ToDeclaration(reg, &d)) sig->params.emplace(reg.name, d);
      }
      e.signature = std::move(sig);
    }
    it = cache_.emplace(std::move(key), std::move(e)).first;
  }
  if (!it->second.signature) *error = it->second.error;
  return it->second.signature;
}

rib::ParamList TypeShaderParameters(const rib::Request& r, ShaderSignatures& signatures,
                                    const std::string& searchPath, rib::DiagnosticSink& sink,
                                    UntypedParameters untyped) {
  bool any = false;
  for (const rib::Parameter& p : r.params) any = any || !p.declared;
  if (!any || r.args.empty() || r.args[0].strings.empty()) return r.params;
  const std::string& shader = r.args[0].strings[0];
  const std::string request(rib::RequestName(r.id));
  const bool keep = untyped == UntypedParameters::Keep;
  std::string why;
  std::shared_ptr<const ShaderSignature> sig = signatures.Find(shader, searchPath, &why);
  rib::ParamList out;
  std::vector<std::string> unknown;  // undeclared, and no shader to type them
  for (const rib::Parameter& p : r.params) {
    if (p.declared) {
      out.push_back(p);
      continue;
    }
    if (!sig) {
      unknown.push_back(p.name);
      if (keep) out.push_back(p);
      continue;
    }
    auto d = sig->params.find(p.name);
    if (d == sig->params.end()) {
      if (keep) {
        sink.Warning(r.loc, request + ": parameter " + Quoted(p.name) +
                                " is written without a declaration: shader \"" + shader +
                                "\" has no parameter of that name");
        out.push_back(p);
      } else {
        sink.Warning(r.loc, request + ": shader \"" + shader + "\" has no parameter " +
                                Quoted(p.name) + "; the value is ignored");
      }
      continue;
    }
    rib::Parameter typed;
    std::string error;
    if (Retype(p, d->second, shader, &typed, &error))
      out.push_back(std::move(typed));
    else
      sink.Error(r.loc, request + ": " + error);
  }
  if (!unknown.empty()) {
    if (keep)
      sink.Warning(r.loc, request + ": " + ParameterNames(unknown) +
                              (unknown.size() == 1 ? " is" : " are") +
                              " written without a declaration: shader \"" + shader + "\" " + why);
    else
      sink.Error(r.loc, request + ": undeclared " + ParameterNames(unknown) + " (shader \"" +
                            shader + "\" " + why + ")");
  }
  return out;
}

CatribTyping::CatribTyping(rib::Target& next, rib::DiagnosticSink& sink,
                           std::string defaultShaderPath)
    : next_(next), sink_(sink), defaultPath_(std::move(defaultShaderPath)) {
  paths_.push_back(defaultPath_);
}

void CatribTyping::Handle(const rib::Request& r) {
  switch (r.id) {
    case rib::RequestId::FrameBegin:
      paths_.push_back(paths_.back());
      break;
    case rib::RequestId::FrameEnd:
      if (paths_.size() > 1) paths_.pop_back();
      break;
    case rib::RequestId::Option:
      if (r.args.empty() || r.args[0].strings.empty() || r.args[0].strings[0] != "searchpath")
        break;
      for (const rib::Parameter& p : r.params)
        if (p.declared && p.name == "shader" && p.decl.type == DataType::String &&
            !p.strings.empty())
          paths_.back() = rib::ExpandSearchPath(p.strings[0], paths_.back(), defaultPath_);
      break;
    default:
      break;
  }
  bool undeclared = false;
  for (const rib::Parameter& p : r.params) undeclared = undeclared || !p.declared;
  if (!undeclared) {
    next_.Handle(r);
    return;
  }
  if (!rib::IsShaderRequest(r.id)) {
    // Option, Attribute, Hider: nothing says what type an undeclared name has.
    std::string what = std::string(rib::RequestName(r.id)) + " \"" +
                       (r.args.empty() || r.args[0].strings.empty() ? "" : r.args[0].strings[0]) +
                       "\"";
    for (const rib::Parameter& p : r.params) {
      std::string message =
          what + ": parameter " + Quoted(p.name) + " has no declaration; written without one";
      if (!p.declared && warned_.insert(message).second) sink_.Warning(r.loc, message);
    }
    next_.Handle(r);
    return;
  }
  rib::Request typed = r;
  typed.params =
      TypeShaderParameters(r, signatures_, paths_.back(), sink_, UntypedParameters::Keep);
  next_.Handle(typed);
}

}  // namespace reyes

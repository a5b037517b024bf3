#pragma once
// Builds rib::Request values by hand, standing in for the parser in tests
// (the graphics-state tests and the primitive tests share these builders).

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "reyes/context.h"
#include "rib/declarations.h"
#include "rib/request.h"

namespace reyes::testing {

/// A float argument.
inline rib::Arg F(float v) {
  rib::Arg a;
  a.kind = rib::Arg::Kind::Float;
  a.floats = {v};
  return a;
}
/// An integer argument.
inline rib::Arg I(int v) {
  rib::Arg a;
  a.kind = rib::Arg::Kind::Int;
  a.ints = {v};
  return a;
}
/// A string argument.
inline rib::Arg S(std::string v) {
  rib::Arg a;
  a.kind = rib::Arg::Kind::String;
  a.strings = {std::move(v)};
  return a;
}
/// A float array argument.
inline rib::Arg FA(std::vector<float> v) {
  rib::Arg a;
  a.kind = rib::Arg::Kind::FloatArray;
  a.floats = std::move(v);
  return a;
}
/// An integer array argument.
inline rib::Arg IA(std::vector<int> v) {
  rib::Arg a;
  a.kind = rib::Arg::Kind::IntArray;
  a.ints = std::move(v);
  return a;
}

/// A uniform string parameter.
inline rib::Parameter StringParam(std::string name, std::string value) {
  rib::Parameter p;
  p.name = std::move(name);
  p.decl.type = rib::DataType::String;
  p.strings = {std::move(value)};
  return p;
}
/// A uniform float parameter (several values make an array).
inline rib::Parameter FloatParam(std::string name, std::vector<float> values) {
  rib::Parameter p;
  p.name = std::move(name);
  p.decl.type = rib::DataType::Float;
  p.decl.arraySize = static_cast<int>(values.size());
  p.decl.isArray = values.size() != 1;
  p.floats = std::move(values);
  return p;
}

/// A parameter from an inline declaration such as "varying color Cs".
inline rib::Parameter Param(const std::string& token, std::vector<float> values) {
  rib::Parameter p;
  std::string error;
  EXPECT_TRUE(rib::ParseDeclaration(token, &p.decl, &p.name, &error)) << error;
  if (p.decl.type == rib::DataType::Integer) p.ints.assign(values.begin(), values.end());
  else p.floats = std::move(values);
  return p;
}
/// A string parameter from an inline declaration such as "constant string name".
inline rib::Parameter DeclaredStringParam(const std::string& token, std::vector<std::string> values) {
  rib::Parameter p;
  std::string error;
  EXPECT_TRUE(rib::ParseDeclaration(token, &p.decl, &p.name, &error)) << error;
  p.strings = std::move(values);
  return p;
}

/// A request by id with positional arguments and parameters (no location).
inline rib::Request MakeRequest(rib::RequestId id, std::vector<rib::Arg> args, rib::ParamList params = {}) {
  rib::Request r;
  r.id = id;
  r.args = std::move(args);
  r.params = std::move(params);
  return r;
}

/// The shared file name of every location built here.
inline std::shared_ptr<const std::string> TestFile() {
  static auto file = std::make_shared<const std::string>("test.rib");
  return file;
}

/// A request by RIB name, at test.rib:line.
rib::Request Make(const std::string& name, std::vector<rib::Arg> args = {},
                  rib::ParamList params = {}, int line = 1);

/// A Context with a collecting sink that keeps every finished Scene.
struct Harness {
  rib::CollectingSink sink;
  std::vector<std::shared_ptr<const Scene>> scenes;
  Context context;

  explicit Harness(ContextOptions options = {});
  /// Sends one request; line numbers count up unless given.
  void Do(const std::string& name, std::vector<rib::Arg> args = {}, rib::ParamList params = {},
          int line = 0);
  /// The last diagnostic line, or "".
  std::string LastLine() const { return sink.lines.empty() ? std::string() : sink.lines.back(); }

 private:
  int nextLine_ = 1;
};

}  // namespace reyes::testing

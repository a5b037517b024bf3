#pragma once
// RIB text through the real parser into a Context, with what came out: the
// scenes handed over at each WorldEnd and every diagnostic. The file is
// called "scene.rib" in diagnostics.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "reyes/context.h"
#include "rib/parser.h"

namespace reyes::testing {

/// What parsing a RIB string gave.
struct ParsedRib {
  rib::CollectingSink sink;
  std::vector<std::shared_ptr<const Scene>> scenes;
  bool ok = false;  ///< the parse reported no error

  /// The diagnostics that contain `text`.
  int Mentions(const std::string& text) const {
    int n = 0;
    for (const std::string& l : sink.lines) n += l.find(text) != std::string::npos;
    return n;
  }
  /// The diagnostics that begin "scene.rib:LINE: KIND:" and contain `text`.
  int At(int line, const std::string& kind, const std::string& text) const {
    int n = 0;
    std::string prefix = "scene.rib:" + std::to_string(line) + ": " + kind + ":";
    for (const std::string& l : sink.lines)
      n += l.rfind(prefix, 0) == 0 && l.find(text) != std::string::npos;
    return n;
  }
  /// Every diagnostic, one a line (for failure messages).
  std::string All() const {
    std::string s;
    for (const std::string& l : sink.lines) s += l + "\n";
    return s;
  }
};

/// Parses `text` into a Context made with `options`.
inline void ParseRib(ParsedRib& out, const std::string& text, ContextOptions options = {},
                     rib::ParseOptions parseOptions = {}) {
  Context context(
      out.sink, [&out](std::shared_ptr<const Scene> s) { out.scenes.push_back(s); },
      std::move(options));
  rib::Parser parser(context, out.sink, std::move(parseOptions));
  out.ok = parser.ParseString(text, "scene.rib");
}

}  // namespace reyes::testing

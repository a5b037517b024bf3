#pragma once
// Helpers for the interpreter tests: compile SL text, set up the slshade
// test grid, run, read values.

#include "slvm/compiler/compiler.h"
#include "slvm/vm/shading_grid.h"
#include "slvm/vm/test_grid.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace slvm::vm::test {

/// Compiles source (one shader) and prepares it; fails the test on errors.
inline std::shared_ptr<const Shader> Compile(const std::string& source, int index = 0) {
    compiler::CompileResult r = compiler::CompileSource(source, "test.sl");
    EXPECT_TRUE(r.ok) << r.diagnostics.Format() << "\n" << source;
    if (!r.ok || int(r.programs.size()) <= index) return nullptr;
    std::string error;
    auto s = Shader::Create(std::move(r.programs[size_t(index)]), &error);
    EXPECT_TRUE(s) << error;
    return s;
}

/// Compiles a file of the standard library.
inline std::shared_ptr<const Shader> CompileStd(const std::string& name) {
    compiler::CompileResult r = compiler::CompileFile(std::string(REYES_SOURCE_DIR) + "/shaders/" + name + ".sl");
    EXPECT_TRUE(r.ok) << r.diagnostics.Format();
    if (!r.ok || r.programs.empty()) return nullptr;
    std::string error;
    auto s = Shader::Create(std::move(r.programs[0]), &error);
    EXPECT_TRUE(s) << error;
    return s;
}

/// The slshade grid (see slvm/vm/test_grid.h), without the normal flip
/// slshade sets for calculatenormal.
inline void SetupGrid(ShadingGrid& g, int w, int h) {
    SetupTestGrid(g, w, h);
    g.options.flipNormals = false;
}

/// Component c of global name at point i.
inline float G(ShadingGrid& g, const char* name, int i, int c = 0) { return g.GlobalView(name).At(i, c); }

} // namespace slvm::vm::test

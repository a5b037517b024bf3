#pragma once
// Finding a shader by name the way the renderer does: in each directory of
// a search path in turn, NAME.slo (read) else NAME.sl (compiled).

#include <string>
#include <vector>

#include "slvm/program.h"

namespace slvm::compiler {

/// Loads the program of the shader called `name`. A name holding a '/' is
/// first tried as a path; then, in each of `dirs` in turn, DIR/NAME.slo is
/// read, else DIR/NAME.sl compiled (#include searched beside it, then in
/// `dirs`; of several shaders in the file, the one called `name`). `path`
/// (may be null) gets the file found, without its extension. False with
/// `error` set when no file is found or the one found does not load.
bool FindShader(const std::string& name, const std::vector<std::string>& dirs, Program& prog,
                std::string* path, std::string* error);

/// The directory of the standard shaders: DIR/share/reyes/shaders of an
/// installed tree, found relative to the running executable (DIR/bin), when
/// it exists; otherwise the source tree's shaders/, as the build found it.
std::string StandardShaderDir();

}  // namespace slvm::compiler

#include "slvm/compiler/find_shader.h"

#include <sys/stat.h>

#include <filesystem>
#include <system_error>

#include "slvm/compiler/compiler.h"
#include "slvm/slo.h"

namespace slvm::compiler {
namespace {

bool IsFile(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace

bool FindShader(const std::string& name, const std::vector<std::string>& dirs, Program& prog,
                std::string* path, std::string* error) {
  std::vector<std::string> candidates;
  if (!name.empty() && name.find('/') != std::string::npos) candidates.push_back(name);
  for (const std::string& d : dirs) candidates.push_back(d + "/" + name);
  for (const std::string& base : candidates) {
    if (IsFile(base + ".slo")) {
      std::string why;
      if (!LoadSlo(base + ".slo", prog, &why)) {
        *error = "cannot read " + base + ".slo: " + why;
        return false;
      }
    } else if (IsFile(base + ".sl")) {
      CompileOptions compile;
      compile.preprocess.includeDirs = dirs;
      CompileResult r = CompileFile(base + ".sl", compile);
      if (!r.ok || r.programs.empty()) {
        *error = "cannot compile " + base + ".sl:\n" + r.diagnostics.Format();
        return false;
      }
      size_t pick = 0;
      for (size_t i = 0; i < r.programs.size(); ++i)
        if (r.programs[i].name == name) pick = i;
      prog = std::move(r.programs[pick]);
    } else {
      continue;
    }
    if (path) *path = base;
    return true;
  }
  std::string joined;
  for (const std::string& d : dirs) joined += (joined.empty() ? "" : ":") + d;
  *error = "not found in the shader search path \"" + joined + "\"";
  return false;
}

std::string StandardShaderDir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = (exe.parent_path() / REYES_SHADERS_FROM_BIN).lexically_normal();
    if (fs::is_directory(installed, ec)) return installed.string();
  }
  return REYES_SHADER_SOURCE_DIR;
}

}  // namespace slvm::compiler

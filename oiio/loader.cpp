#include "oiio/loader.h"

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace reyes_oiio {
namespace {

struct Opened {
  const Module* module = nullptr;
  std::string error;
};

std::atomic<bool> loaded{false};

Opened Open() {
  Opened result;
  const std::string path = ModulePath();
  const std::string what = "cannot load the OpenImageIO module \"" + path + "\"";
  // RTLD_LOCAL: OpenImageIO's libraries resolve among themselves, and
  // nothing of theirs reaches the renderer's symbol lookups.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    result.error = what + ": " + (why ? why : "unknown error") + " (REYES_OIIO_MODULE may name the file)";
    return result;
  }
  using EntryPoint = const Module* (*)();
  auto entry = reinterpret_cast<EntryPoint>(::dlsym(handle, kEntryPoint));
  const Module* module = entry ? entry() : nullptr;
  if (!module) {
    result.error = what + ": it has no " + kEntryPoint + " table";
  } else if (module->version != kModuleVersion) {
    result.error = what + ": it is version " + std::to_string(module->version) + ", this program needs " +
                   std::to_string(kModuleVersion) + " (rebuild it)";
  } else {
    result.module = module;
    loaded.store(true, std::memory_order_release);
    return result;
  }
  // Never closed when loaded: OpenImageIO's static state lives until exit.
  ::dlclose(handle);
  return result;
}

}  // namespace

std::string ModulePath() {
  const char* env = std::getenv("REYES_OIIO_MODULE");
  if (env && *env) return env;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    // Beside the executable, else where an installed tree keeps it (DIR/bin
    // -> DIR/lib/reyes).
    for (const std::filesystem::path& dir :
         {exe.parent_path(), exe.parent_path() / REYES_MODULE_FROM_BIN}) {
      const std::filesystem::path candidate = (dir / REYES_OIIO_MODULE_FILE).lexically_normal();
      if (std::filesystem::exists(candidate, ec)) return candidate.string();
    }
  }
  return REYES_OIIO_MODULE_BUILD_PATH;
}

const Module* Load(std::string* error) {
  static const Opened opened = Open();  // once, whichever thread comes first
  if (!opened.module && error) *error = opened.error;
  return opened.module;
}

bool IsLoaded() { return loaded.load(std::memory_order_acquire); }

}  // namespace reyes_oiio

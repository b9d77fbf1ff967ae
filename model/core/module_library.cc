#include "model/core/module_library.h"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

#ifndef EYEHAND_INSTALL_MODULE_DIR
#error "EYEHAND_INSTALL_MODULE_DIR (LIBDIR/eyehand of the install) is set by model/core/CMakeLists.txt"
#endif

namespace eyehand {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> module_folders(const void* anchor) {
  std::vector<fs::path> out;
  Dl_info info{};
  if (anchor && dladdr(anchor, &info) != 0 && info.dli_fname && *info.dli_fname) {
    std::error_code ec;
    fs::path self = fs::canonical(info.dli_fname, ec);
    if (ec) self = info.dli_fname;
    out.push_back(self.parent_path() / "eyehand");
    out.push_back(self.parent_path().parent_path() / "lib" / "eyehand");
  }
  out.emplace_back(EYEHAND_INSTALL_MODULE_DIR);
  return out;
}

}  // namespace

void* module_entry(const std::string& file, const char* entry, const void* anchor) {
  std::string looked, why;
  for (const fs::path& folder : module_folders(anchor)) {
    const fs::path candidate = folder / file;
    looked += (looked.empty() ? "" : ", ") + folder.string();
    std::error_code ec;
    if (!fs::exists(candidate, ec)) continue;
    // RTLD_NODELETE: the module's code stays mapped for the life of the process, so a frame
    // decoded by it, an exception it threw or a camera thread it started never outlives it.
    void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (!handle) {
      const char* err = dlerror();
      why = candidate.string() + " cannot be loaded: " + (err ? err : "unknown dlopen error");
      continue;
    }
    dlerror();
    void* symbol = dlsym(handle, entry);
    if (symbol) return symbol;
    const char* err = dlerror();
    throw std::runtime_error(candidate.string() + " has no entry '" + entry + "'" + (err ? std::string(" (") + err + ")" : ""));
  }
  throw std::runtime_error("eyehand's module " + file + " " + (why.empty() ? "is not in any of " + looked : why + " (looked in " + looked + ")") +
                           ": build or install eyehand whole (the module is part of it)");
}

}  // namespace eyehand

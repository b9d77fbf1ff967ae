#include "rig/output_folder.h"

#include <stdexcept>
#include <string>
#include <system_error>

namespace eyehand::rig {

namespace fs = std::filesystem;

void prepare_output_folder(const fs::path& dir, bool force, const char* option) {
  std::error_code ec;
  const std::string name = std::string(option) + " '" + dir.string() + "'";
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw std::runtime_error(name + ": exists and is not a folder");
  if (fs::exists(dir, ec) && !fs::is_empty(dir, ec)) {
    if (!force) {
      throw std::runtime_error(name + ": the folder is not empty; choose a new one, or pass --force to empty it first");
    }
    const fs::path target = fs::weakly_canonical(dir, ec);
    const fs::path here = fs::current_path(ec);
    const auto rel = here.lexically_relative(target);
    if (!rel.empty() && *rel.begin() != "..") {
      throw std::runtime_error(name + ": holds the current folder; not emptied even with --force");
    }
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      fs::remove_all(entry.path(), ec);
      if (ec) throw std::runtime_error(name + ": cannot remove '" + entry.path().string() + "': " + ec.message());
    }
  }
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(name + ": cannot create: " + ec.message());
}

}  // namespace eyehand::rig

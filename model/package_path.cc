#include "model/package_path.h"

#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace eyehand::model {
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> split_path_list(const char* env_name) {
  std::vector<fs::path> out;
  const char* value = std::getenv(env_name);
  if (value == nullptr) return out;
  std::stringstream in(value);
  std::string item;
  while (std::getline(in, item, ':')) {
    if (!item.empty()) out.emplace_back(item);
  }
  return out;
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

fs::path absolute_normal(const fs::path& p) {
  std::error_code ec;
  fs::path abs = fs::absolute(p, ec);
  return (ec ? p : abs).lexically_normal();
}

}  // namespace

fs::path resolve_mesh_path(const std::string& filename, const fs::path& urdf_dir,
                           const std::vector<fs::path>& package_roots) {
  std::vector<fs::path> tried;
  auto try_path = [&](const fs::path& p) {
    tried.push_back(absolute_normal(p));
    return is_file(tried.back());
  };

  const std::string package_prefix = "package://";
  const std::string file_prefix = "file://";
  if (filename.rfind(package_prefix, 0) == 0) {
    const std::string rest_of_url = filename.substr(package_prefix.size());
    const auto slash = rest_of_url.find('/');
    if (slash == std::string::npos || slash == 0) {
      throw std::runtime_error("mesh '" + filename + "': expected package://NAME/path");
    }
    const std::string package = rest_of_url.substr(0, slash);
    const fs::path rest = rest_of_url.substr(slash + 1);
    auto try_root = [&](const fs::path& root) {
      if (try_path(root / package / rest)) return true;
      return root.filename() == package && try_path(root / rest);
    };
    for (const fs::path& root : package_roots) {
      if (try_root(root)) return tried.back();
    }
    for (fs::path dir = absolute_normal(urdf_dir); !dir.empty(); dir = dir.parent_path()) {
      if (dir.filename() == package && try_path(dir / rest)) return tried.back();
      if (dir == dir.parent_path()) break;
    }
    for (const char* env : {"EYEHAND_PACKAGE_PATH", "ROS_PACKAGE_PATH"}) {
      for (const fs::path& root : split_path_list(env)) {
        if (try_root(root)) return tried.back();
      }
    }
  } else if (filename.rfind(file_prefix, 0) == 0) {
    if (try_path(filename.substr(file_prefix.size()))) return tried.back();
  } else {
    const fs::path p(filename);
    if (try_path(p.is_absolute() ? p : urdf_dir / p)) return tried.back();
  }

  std::string message = "mesh '" + filename + "' not found (tried";
  if (tried.empty()) message += " nothing: no package roots and no ancestor folder named after the package";
  for (std::size_t i = 0; i < tried.size(); ++i) message += (i ? ", " : " ") + tried[i].string();
  message += ")";
  throw std::runtime_error(message);
}

}  // namespace eyehand::model

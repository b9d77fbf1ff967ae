#include "tools/protocols/completion.h"

#include "rig/atomic_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace eyehand::protocols {
namespace {

namespace fs = std::filesystem;
constexpr const char* kManifest = "manifest.json";

// Files still being written: rig::write_file_atomic's ".NAME.partial" and the network
// writer's "NAME.tmp".
bool is_temporary(const fs::path& file) {
  const std::string name = file.filename().string();
  return (name.starts_with(".") && file.extension() == ".partial") || file.extension() == ".tmp";
}

}  // namespace

void write_completion_manifest(const fs::path& dir, const std::string& command) {
  std::vector<std::pair<std::string, std::uintmax_t>> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || is_temporary(e.path())) continue;
    const std::string rel = fs::relative(e.path(), dir).generic_string();
    if (rel != kManifest) files.emplace_back(rel, e.file_size());
  }
  std::sort(files.begin(), files.end());
  nlohmann::ordered_json m;
  m["command"] = command;
  m["files"] = nlohmann::ordered_json::array();
  for (const auto& [path, bytes] : files) m["files"].push_back({{"path", path}, {"bytes", bytes}});
  m["complete"] = true;  // last: written after every file it lists is in place
  rig::write_file_atomic(dir / kManifest, m.dump(2) + "\n");
}

void require_complete_folder(const fs::path& dir) {
  const fs::path file = dir / kManifest;
  const std::string rerun = ": the run that wrote it was interrupted or failed; run it again (with --force)";
  std::ifstream in(file);
  if (!in) throw std::runtime_error(dir.string() + ": incomplete, no " + kManifest + rerun);
  const auto m = nlohmann::json::parse(in, nullptr, false);
  if (m.is_discarded() || !m.is_object() || m.value("complete", false) != true || !m.contains("files") ||
      !m["files"].is_array())
    throw std::runtime_error(file.string() + ": does not say \"complete\": true with its files" + rerun);
  for (const auto& f : m["files"]) {
    const std::string path = f.value("path", "");
    std::error_code ec;
    const auto bytes = fs::file_size(dir / path, ec);
    if (path.empty() || ec || !f.contains("bytes") || f["bytes"] != bytes)
      throw std::runtime_error(file.string() + ": lists '" + path + "', which is missing or of another size" + rerun);
  }
}

}  // namespace eyehand::protocols

#include "tools/protocols/completion.h"

#include "model/input_file.h"
#include "model/core/atomic_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace eyehand::protocols {
namespace {

namespace fs = std::filesystem;
constexpr const char* kManifest = "manifest.json";

// Files still being written: eyehand::write_file_atomic's ".NAME.partial" and the network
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
  eyehand::write_file_atomic(dir / kManifest, m.dump(2) + "\n");
}

std::vector<CompletedFile> parse_completion_manifest(const std::string& text, const std::string& label) {
  const std::string rerun = ": the run that wrote it was interrupted or failed; run it again (with --force)";
  const auto m = nlohmann::json::parse(text, nullptr, false);
  // Compared, never converted: a mistyped field is "not complete", not a library exception.
  if (m.is_discarded() || !m.is_object() || !m.contains("complete") || m["complete"] != true || !m.contains("files") ||
      !m["files"].is_array())
    throw std::runtime_error(label + ": does not say \"complete\": true with its files" + rerun);
  std::vector<CompletedFile> files;
  for (const auto& f : m["files"]) {
    const bool typed = f.is_object() && f.contains("path") && f["path"].is_string() && f.contains("bytes") &&
                       f["bytes"].is_number_unsigned();
    if (!typed) throw std::runtime_error(label + ": a files entry is not {\"path\": name, \"bytes\": size}" + rerun);
    const fs::path path = f["path"].get<std::string>();
    const auto rel = path.lexically_normal();
    if (path.empty() || path.is_absolute() || rel.empty() || *rel.begin() == "..")
      throw std::runtime_error(label + ": lists '" + model::quote_for_message(path.string()) +
                               "', which is not a file inside the folder" + rerun);
    files.push_back({path, f["bytes"].get<std::uintmax_t>()});
  }
  return files;
}

void require_complete_folder(const fs::path& dir) {
  const fs::path file = dir / kManifest;
  const std::string rerun = ": the run that wrote it was interrupted or failed; run it again (with --force)";
  std::error_code ec;
  if (!fs::exists(file, ec)) throw std::runtime_error(dir.string() + ": incomplete, no " + kManifest + rerun);
  for (const auto& f : parse_completion_manifest(model::read_input_file(file, model::InputKind::kManifest), file.string())) {
    const auto bytes = fs::file_size(dir / f.path, ec);
    if (ec || bytes != f.bytes)
      throw std::runtime_error(file.string() + ": lists '" + model::quote_for_message(f.path.string()) +
                               "', which is missing or of another size" + rerun);
  }
}

}  // namespace eyehand::protocols

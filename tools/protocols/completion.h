// The completion marker of an output folder that a later command reads (eyehand train's
// and reproduce's networks): DIR/manifest.json, written last, once every other file is
// in place, naming the command and every file with its size. A folder without it was
// left by an interrupted run, however complete its files look one by one.
#pragma once

#include <filesystem>
#include <cstdint>
#include <string>
#include <vector>

namespace eyehand::protocols {

// Writes DIR/manifest.json: {"command": COMMAND, "files": [{"path", "bytes"}...],
// "complete": true}, listing every regular file under DIR except temporary ones
// (eyehand::partial_path names). Throws std::runtime_error naming the file on I/O errors.
void write_completion_manifest(const std::filesystem::path& dir, const std::string& command);

// A file a completion manifest lists: its path inside the folder and its size.
struct CompletedFile {
  std::filesystem::path path;
  std::uintmax_t bytes = 0;
};
// The files a manifest.json's text lists. Throws std::runtime_error naming `label` when
// it is not JSON, does not say "complete": true, or lists an entry that is not
// {"path": relative path inside the folder, "bytes": count}.
std::vector<CompletedFile> parse_completion_manifest(const std::string& text, const std::string& label);

// Throws std::runtime_error naming DIR when its manifest.json is missing, unreadable,
// does not say "complete": true, or lists a file that is absent or of another size.
void require_complete_folder(const std::filesystem::path& dir);

}  // namespace eyehand::protocols

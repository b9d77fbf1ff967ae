// The completion marker of an output folder that a later command reads (eyehand train's
// and reproduce's networks): DIR/manifest.json, written last, once every other file is
// in place, naming the command and every file with its size. A folder without it was
// left by an interrupted run, however complete its files look one by one.
#pragma once

#include <filesystem>
#include <string>

namespace eyehand::protocols {

// Writes DIR/manifest.json: {"command": COMMAND, "files": [{"path", "bytes"}...],
// "complete": true}, listing every regular file under DIR except temporary ones
// (rig::partial_path names). Throws std::runtime_error naming the file on I/O errors.
void write_completion_manifest(const std::filesystem::path& dir, const std::string& command);

// Throws std::runtime_error naming DIR when its manifest.json is missing, unreadable,
// does not say "complete": true, or lists a file that is absent or of another size.
void require_complete_folder(const std::filesystem::path& dir);

}  // namespace eyehand::protocols

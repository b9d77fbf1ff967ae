// The output-folder policy of every command that writes a folder (dump, view, track,
// train, evaluate, reach, reproduce, pointing collect and reproduce, sim, recordings):
// the folder is created when absent and used when empty; a non-empty folder is refused,
// naming it, so no earlier run is overwritten silently and no stale file of a longer
// earlier run survives beside the new ones. `force` empties it first instead.
#pragma once

#include <filesystem>

namespace eyehand::rig {

// Throws std::runtime_error naming the folder (and `option`, the command-line option
// that chose it) when it is not empty and `force` is false, when it is a file, or when
// it contains the current working folder (never emptied, even forced).
void prepare_output_folder(const std::filesystem::path& dir, bool force, const char* option = "--out");

}  // namespace eyehand::rig

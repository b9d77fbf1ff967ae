// The output-folder policy of every command that writes a folder (dump, view, track,
// train, evaluate, reach, reproduce, pointing collect and reproduce, sim, recordings):
// the folder is created when absent and used when empty; a non-empty folder is refused,
// naming it, so no earlier run is overwritten silently and no stale file of a longer
// earlier run survives beside the new ones. `force` empties it first instead.
//
// One writer per folder: the run holds an exclusive flock(2) on the folder itself for
// as long as it keeps the returned OutputFolder, so a second run into the same folder
// is refused (naming the holder's process) instead of interleaving its files with the
// first's. The lock is the kernel's: it goes with the process, a killed run leaves no
// lock file behind.
#pragma once

#include <filesystem>
#include <vector>

namespace eyehand::rig {

class OutputFolder {
 public:
  OutputFolder(std::filesystem::path dir, int fd, bool created) : dir_(std::move(dir)), fd_(fd), created_(created) {}
  OutputFolder(OutputFolder&& other) noexcept;
  OutputFolder& operator=(OutputFolder&&) = delete;
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  // Releases the lock; a folder this run created and left empty (it failed before
  // writing anything) is removed, so a failed command leaves no empty folder behind.
  ~OutputFolder();

  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path dir_;
  int fd_ = -1;
  bool created_ = false;
};

// Prepares `dir` and locks it for the caller's run. Throws std::runtime_error naming the
// folder (and `option`, the command-line option that chose it) when it is not empty and
// `force` is false, when it is a file, when it contains the current working folder
// (never emptied, even forced), when another process holds its lock (naming that
// process), or when it contains or lies inside one of `inputs` (the files and folders
// the run reads: networks, data sets, recordings, the rig file), which --force would
// delete before the run reads them.
[[nodiscard]] OutputFolder prepare_output_folder(const std::filesystem::path& dir, bool force, const char* option = "--out",
                                                 const std::vector<std::filesystem::path>& inputs = {});

// `inner` is `outer` or lies inside it (both made absolute, symbolic links resolved
// where they exist).
bool is_within(const std::filesystem::path& inner, const std::filesystem::path& outer);

// The process holding a flock on `path` (from /proc/locks), or 0 when none is found.
long flock_holder(const std::filesystem::path& path);

}  // namespace eyehand::rig

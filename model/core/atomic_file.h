// Files that are either absent or complete: written under a temporary name in the
// same folder, flushed, then renamed (rename is atomic on POSIX file systems), so a
// killed process never leaves a half-written file under the final name. The one home
// of write-then-rename: every output file of every command goes through here.
// The file is fsynced before the rename and its folder after it: without that, a power
// loss can leave the new name pointing at an empty file (ext4's delayed allocation).
// Standard library only (floor 0): the learner's saved networks, the vision's calibrations
// and the rig's recordings all publish through it. model/image_files adds images.
#pragma once

#include <filesystem>
#include <fstream>
#include <string_view>

namespace eyehand {

// The temporary name of `file` while it is written: ".NAME.partial" beside it.
std::filesystem::path partial_path(const std::filesystem::path& file);

// When a written file reaches the disk. kLater is for many files of one whole (a
// recording's frames) that a later sync_file_system() makes durable at once before the
// file that says the whole is complete is written: an fsync per frame costs milliseconds.
enum class Durability { kNow, kLater };

// Throws std::runtime_error naming the file and the OS error.
void write_file_atomic(const std::filesystem::path& file, std::string_view bytes, Durability d = Durability::kNow);
void write_file_atomic(const std::filesystem::path& file, const void* data, std::size_t size, Durability d = Durability::kNow);
// Publishes a closed temporary file (written by the caller) as `file`: fsync, rename,
// fsync of the folder. Throws std::runtime_error naming the file and the OS error.
void publish_file(const std::filesystem::path& partial, const std::filesystem::path& file);
// Renames a finished folder into place (`folder` must not exist) and syncs its parent.
void publish_folder(const std::filesystem::path& partial, const std::filesystem::path& folder);
// Everything written so far on the file system that holds `path` reaches the disk (syncfs).
void sync_file_system(const std::filesystem::path& path);
// A copy of `source` published as `file` (source may be on another file system).
void copy_file_atomic(const std::filesystem::path& source, const std::filesystem::path& file);

// A file written as a stream (a CSV growing row by row) and published by commit();
// destroyed without commit(), it removes its temporary file and `file` never appears.
class AtomicFileStream {
 public:
  // Throws std::runtime_error naming the temporary file when it cannot be created.
  explicit AtomicFileStream(std::filesystem::path file);
  ~AtomicFileStream();
  AtomicFileStream(const AtomicFileStream&) = delete;
  AtomicFileStream& operator=(const AtomicFileStream&) = delete;

  std::ostream& stream() { return out_; }
  template <typename T>
  AtomicFileStream& operator<<(const T& value) {
    out_ << value;
    return *this;
  }
  // Flushes, closes and renames. Throws std::runtime_error naming the file on any
  // write error seen since construction.
  void commit();
  const std::filesystem::path& path() const { return file_; }

 private:
  std::filesystem::path file_, partial_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace eyehand

// Files that are either absent or complete: written under a temporary name in the
// same folder, flushed, then renamed (rename is atomic on POSIX file systems), so a
// killed process never leaves a half-written file under the final name. The one home
// of write-then-rename: every output file of every command goes through here.
#pragma once

#include <opencv2/core.hpp>

#include <filesystem>
#include <fstream>
#include <string_view>

namespace eyehand::rig {

// The temporary name of `file` while it is written: ".NAME.partial" beside it.
std::filesystem::path partial_path(const std::filesystem::path& file);

// Throws std::runtime_error naming the file and the OS error.
void write_file_atomic(const std::filesystem::path& file, std::string_view bytes);
void write_file_atomic(const std::filesystem::path& file, const void* data, std::size_t size);
// An image encoded as PNG (lossless) and published as `file`.
void write_png_atomic(const std::filesystem::path& file, const cv::Mat& image);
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

}  // namespace eyehand::rig

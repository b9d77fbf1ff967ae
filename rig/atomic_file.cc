#include "rig/atomic_file.h"

#include <opencv2/imgcodecs.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace eyehand::rig {

namespace {
[[noreturn]] void fail(const std::filesystem::path& file, const char* what) {
  throw std::runtime_error("cannot write '" + file.string() + "': " + what + ": " + std::strerror(errno));
}
}  // namespace

std::filesystem::path partial_path(const std::filesystem::path& file) {
  return file.parent_path() / ("." + file.filename().string() + ".partial");
}

void write_file_atomic(const std::filesystem::path& file, const void* data, std::size_t size) {
  const std::filesystem::path tmp = partial_path(file);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(tmp, "open");
  const char* p = static_cast<const char*>(data);
  std::size_t left = size;
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      fail(tmp, "write");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) fail(tmp, "close");
  if (std::rename(tmp.c_str(), file.c_str()) != 0) fail(file, "rename");
}

void write_file_atomic(const std::filesystem::path& file, std::string_view bytes) {
  write_file_atomic(file, bytes.data(), bytes.size());
}

void write_png_atomic(const std::filesystem::path& file, const cv::Mat& image) {
  std::vector<unsigned char> png;
  if (image.empty() || !cv::imencode(".png", image, png)) throw std::runtime_error("cannot encode '" + file.string() + "' as PNG");
  write_file_atomic(file, png.data(), png.size());
}

void copy_file_atomic(const std::filesystem::path& source, const std::filesystem::path& file) {
  std::ifstream in(source, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + source.string() + "'");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("cannot read '" + source.string() + "'");
  write_file_atomic(file, bytes);
}

AtomicFileStream::AtomicFileStream(std::filesystem::path file)
    : file_(std::move(file)), partial_(partial_path(file_)), out_(partial_, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot write '" + partial_.string() + "': " + std::strerror(errno));
}

AtomicFileStream::~AtomicFileStream() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(partial_, ec);  // an abandoned file never appears
}

void AtomicFileStream::commit() {
  if (committed_) return;
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  if (!written || out_.fail()) throw std::runtime_error("cannot write '" + partial_.string() + "'");
  if (std::rename(partial_.c_str(), file_.c_str()) != 0) fail(file_, "rename");
  committed_ = true;
}

}  // namespace eyehand::rig

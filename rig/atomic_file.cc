#include "rig/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace eyehand::rig {

namespace {
[[noreturn]] void fail(const std::filesystem::path& file, const char* what) {
  throw std::runtime_error("cannot write '" + file.string() + "': " + what + ": " + std::strerror(errno));
}
}  // namespace

void write_file_atomic(const std::filesystem::path& file, const void* data, std::size_t size) {
  const std::filesystem::path tmp = file.parent_path() / ("." + file.filename().string() + ".partial");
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

}  // namespace eyehand::rig

#include "model/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iterator>
#include <locale>
#include <stdexcept>
#include <string>

namespace eyehand {

namespace {
[[noreturn]] void fail(const std::filesystem::path& file, const char* what) {
  throw std::runtime_error("cannot write '" + file.string() + "': " + what + ": " + std::strerror(errno));
}

// Opens `path` read-only, runs `sync` on it and closes it; EINVAL means the file system
// cannot sync that kind of file (a folder on some FUSE mounts), which is not an error.
template <typename Sync>
void sync_path(const std::filesystem::path& path, int flags, Sync sync, const char* what) {
  const std::filesystem::path p = path.empty() ? std::filesystem::path(".") : path;
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC | flags);
  if (fd < 0) fail(p, what);
  if (sync(fd) != 0 && errno != EINVAL) {
    const int saved = errno;
    ::close(fd);
    errno = saved;
    fail(p, what);
  }
  ::close(fd);
}

// A failure while `file` is written under its temporary name: both named, the one the
// caller asked for first.
[[noreturn]] void fail_through(const std::filesystem::path& file, const std::filesystem::path& tmp, const char* what) {
  throw std::runtime_error("cannot write '" + file.string() + "' (through '" + tmp.string() + "'): " + what + ": " +
                           std::strerror(errno));
}

void sync_folder(const std::filesystem::path& folder) { sync_path(folder, O_DIRECTORY, ::fsync, "fsync of the folder"); }
}  // namespace

std::filesystem::path partial_path(const std::filesystem::path& file) {
  return file.parent_path() / ("." + file.filename().string() + ".partial");
}

void write_file_atomic(const std::filesystem::path& file, const void* data, std::size_t size, Durability d) {
  const std::filesystem::path tmp = partial_path(file);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail_through(file, tmp, "open");
  // On every failure the temporary goes too: a full disk leaves no .NAME.partial behind.
  const auto give_up = [&](const char* what, bool open) {
    const int saved = errno;
    if (open) ::close(fd);
    ::unlink(tmp.c_str());
    errno = saved;
    fail_through(file, tmp, what);
  };
  const char* p = static_cast<const char*>(data);
  std::size_t left = size;
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      give_up("write", true);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (d == Durability::kNow && ::fsync(fd) != 0) give_up("fsync", true);
  if (::close(fd) != 0) give_up("close", false);
  if (std::rename(tmp.c_str(), file.c_str()) != 0) give_up("rename", false);
  if (d == Durability::kNow) sync_folder(file.parent_path());
}

void write_file_atomic(const std::filesystem::path& file, std::string_view bytes, Durability d) {
  write_file_atomic(file, bytes.data(), bytes.size(), d);
}

void publish_file(const std::filesystem::path& partial, const std::filesystem::path& file) {
  sync_path(partial, 0, ::fsync, "fsync");
  if (std::rename(partial.c_str(), file.c_str()) != 0) fail(file, "rename");
  sync_folder(file.parent_path());
}

void publish_folder(const std::filesystem::path& partial, const std::filesystem::path& folder) {
  sync_folder(partial);
  if (std::rename(partial.c_str(), folder.c_str()) != 0) fail(folder, "rename");
  sync_folder(folder.parent_path());
}

void sync_file_system(const std::filesystem::path& path) { sync_path(path, 0, ::syncfs, "syncfs"); }

void copy_file_atomic(const std::filesystem::path& source, const std::filesystem::path& file) {
  std::ifstream in(source, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + source.string() + "'");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("cannot read '" + source.string() + "'");
  write_file_atomic(file, bytes);
}

AtomicFileStream::AtomicFileStream(std::filesystem::path file)
    : file_(std::move(file)), partial_(partial_path(file_)), out_(partial_, std::ios::binary | std::ios::trunc) {
  if (!out_) fail_through(file_, partial_, "open");
  // A file's numbers do not depend on the locale a host program set globally ("1.000").
  out_.imbue(std::locale::classic());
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
  publish_file(partial_, file_);
  committed_ = true;
}

}  // namespace eyehand

#include "rig/output_folder.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

namespace eyehand::rig {

namespace fs = std::filesystem;

namespace {

void check_inputs(const fs::path& dir, const std::vector<fs::path>& inputs, const std::string& name) {
  std::error_code ec;
  for (const fs::path& input : inputs) {
    if (input.empty()) continue;
    if (is_within(input, dir)) {
      throw std::runtime_error(name + ": holds '" + input.string() +
                               "', an input of this run; write the output to another folder");
    }
    if (fs::is_directory(input, ec) && is_within(dir, input)) {
      throw std::runtime_error(name + ": lies inside '" + input.string() +
                               "', an input of this run; write the output to another folder");
    }
  }
}

}  // namespace

bool is_within(const fs::path& inner, const fs::path& outer) {
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(fs::absolute(inner, ec), ec);
  const fs::path b = fs::weakly_canonical(fs::absolute(outer, ec), ec);
  const fs::path rel = a.lexically_relative(b);
  return !rel.empty() && *rel.begin() != "..";
}

long flock_holder(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return 0;
  char device[64];
  std::snprintf(device, sizeof device, "%02x:%02x:%ju", major(st.st_dev), minor(st.st_dev),
                static_cast<std::uintmax_t>(st.st_ino));
  const std::string inode = ":" + std::to_string(st.st_ino);
  std::ifstream locks("/proc/locks");
  std::string line;
  long same_inode = 0;
  int inode_matches = 0;
  while (std::getline(locks, line)) {
    // "1: FLOCK  ADVISORY  WRITE 1234 08:01:5678 0 EOF"
    std::istringstream fields(line);
    std::string id, kind, advisory, mode, pid, where;
    if (!(fields >> id >> kind >> advisory >> mode >> pid >> where) || kind != "FLOCK") continue;
    if (where == device) return std::atol(pid.c_str());
    // Layered file systems (overlayfs) may report another device than stat does.
    if (where.size() > inode.size() && where.compare(where.size() - inode.size(), inode.size(), inode) == 0) {
      same_inode = std::atol(pid.c_str());
      ++inode_matches;
    }
  }
  return inode_matches == 1 ? same_inode : 0;
}

OutputFolder::OutputFolder(OutputFolder&& other) noexcept
    : dir_(std::move(other.dir_)), fd_(other.fd_), created_(other.created_) {
  other.fd_ = -1;
  other.created_ = false;
}

OutputFolder::~OutputFolder() {
  if (fd_ < 0) return;
  std::error_code ec;
  if (created_ && fs::is_empty(dir_, ec) && !ec) fs::remove(dir_, ec);  // still locked: no one else is in it
  ::close(fd_);
}

OutputFolder prepare_output_folder(const fs::path& dir, bool force, const char* option, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  const std::string name = std::string(option) + " '" + dir.string() + "'";
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw std::runtime_error(name + ": exists and is not a folder");
  check_inputs(dir, inputs, name);
  const bool created = !fs::exists(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(name + ": cannot create: " + ec.message());

  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(name + ": cannot open: " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd);
    if (err != EWOULDBLOCK) throw std::runtime_error(name + ": cannot lock: " + std::strerror(err));
    const long holder = flock_holder(dir);
    throw std::runtime_error(name + ": in use by another run" +
                             (holder > 0 ? " (process " + std::to_string(holder) + ")" : std::string()) +
                             "; wait for it to end, or choose another folder");
  }
  OutputFolder folder(dir, fd, created);  // from here the lock is released on every path

  if (!fs::is_empty(dir, ec)) {
    if (!force) {
      throw std::runtime_error(name + ": the folder is not empty; choose a new one, or pass --force to empty it first");
    }
    const fs::path target = fs::weakly_canonical(dir, ec);
    const fs::path here = fs::current_path(ec);
    const auto rel = here.lexically_relative(target);
    if (!rel.empty() && *rel.begin() != "..") {
      throw std::runtime_error(name + ": holds the current folder; not emptied even with --force");
    }
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      fs::remove_all(entry.path(), ec);
      if (ec) throw std::runtime_error(name + ": cannot remove '" + entry.path().string() + "': " + ec.message());
    }
  }
  return folder;
}

}  // namespace eyehand::rig

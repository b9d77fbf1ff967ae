#include "rig/backends/camera/frame_stamps.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <unistd.h>

namespace eyehand::rig::camera {

FrameStampReader::FrameStampReader(std::filesystem::path path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("stamps file " + path_.string() + ": " + std::strerror(errno));
}

FrameStampReader::~FrameStampReader() {
  if (fd_ >= 0) ::close(fd_);
}

bool FrameStampReader::next_line(std::string& line) {
  for (;;) {
    const auto end = buffer_.find('\n');
    if (end != std::string::npos) {
      line = buffer_.substr(0, end);
      buffer_.erase(0, end + 1);
      ++line_number_;
      return true;
    }
    char chunk[4096];
    const ssize_t n = ::read(fd_, chunk, sizeof chunk);  // a regular file: 0 at its current end
    if (n <= 0) return false;
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

bool FrameStampReader::stamp_of(std::uint64_t index, double timeout_s, std::int64_t& ns, std::string& why) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::string line;
  for (;;) {
    while (next_line(line)) {
      std::istringstream in(line);
      std::uint64_t i = 0;
      std::int64_t t = 0;
      std::string rest;
      if (!(in >> i >> t) || (in >> rest)) {
        why = path_.string() + ":" + std::to_string(line_number_) + ": expected \"<frame index> <ns>\", got \"" + line + "\"";
        return false;
      }
      if (i == index) {
        ns = t;
        return true;
      }
      if (i > index) {
        why = path_.string() + ":" + std::to_string(line_number_) + ": frame " + std::to_string(i) + " follows frame " +
              std::to_string(index) + "'s place: the stamps and the stream disagree";
        return false;
      }
      // i < index: a frame the stream has not delivered (dropped before decoding): skip it
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      why = path_.string() + ": no stamp for frame " + std::to_string(index) + " within " + std::to_string(timeout_s) + " s";
      return false;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
}

}  // namespace eyehand::rig::camera

#include "rig/backends/camera/frame_stamps.h"

#include "model/input_file.h"

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace eyehand::rig::camera {

FrameStampReader::FrameStampReader(std::filesystem::path path) : path_(std::move(path)) {
  // Non-blocking: a FIFO's open would wait for a writer, its reads for data, and the
  // read_timeout would never be looked at. The file is polled as it grows, so it must be
  // a regular one.
  fd_ = ::open(path_.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd_ < 0) throw std::runtime_error("stamps file " + path_.string() + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("stamps file " + path_.string() +
                             ": not a regular file (a FIFO or device cannot be polled as it grows)");
  }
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
    if (buffer_.size() > kMaxStampLineBytes) {
      line = buffer_.substr(0, kMaxStampLineBytes + 1);  // refused by the parser as too long
      buffer_.clear();
      ++line_number_;
      return true;
    }
    char chunk[4096];
    const ssize_t n = ::read(fd_, chunk, sizeof chunk);  // a regular file: 0 at its current end
    if (n <= 0) return false;
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

std::string parse_stamp_line(const std::string& line, std::uint64_t& index, std::int64_t& ns) {
  const auto bad = [&] { return "expected \"<frame index> <ns>\", got \"" + model::quote_for_message(line) + "\""; };
  if (line.size() > kMaxStampLineBytes) return bad();
  const char* p = line.data();
  const char* end = p + line.size();
  if (end > p && end[-1] == '\r') --end;
  const auto [after_index, e1] = std::from_chars(p, end, index);
  if (e1 != std::errc() || after_index == end || *after_index != ' ') return bad();
  const char* q = after_index;
  while (q < end && *q == ' ') ++q;
  const auto [after_ns, e2] = std::from_chars(q, end, ns);
  if (e2 != std::errc() || after_ns != end) return bad();
  if (ns <= 0 || ns > kMaxStampNs) {
    return "frame " + std::to_string(index) + ": stamp " + std::to_string(ns) + " ns is outside (0, " +
           std::to_string(kMaxStampNs) + "] ns (a steady clock's time since boot)";
  }
  return "";
}

bool FrameStampReader::stamp_of(std::uint64_t index, double timeout_s, std::int64_t& ns, std::string& why) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::string line;
  for (;;) {
    while (next_line(line)) {
      std::uint64_t i = 0;
      std::int64_t t = 0;
      if (const std::string problem = parse_stamp_line(line, i, t); !problem.empty()) {
        why = path_.string() + ":" + std::to_string(line_number_) + ": " + problem;
        return false;
      }
      if (last_ns_ && t <= *last_ns_) {
        why = path_.string() + ":" + std::to_string(line_number_) + ": frame " + std::to_string(i) + "'s stamp " +
              std::to_string(t) + " ns does not follow the previous one, " + std::to_string(*last_ns_) +
              " ns: stamps must increase";
        return false;
      }
      last_ns_ = t;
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

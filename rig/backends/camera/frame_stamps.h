// Frame stamps carried beside a video stream: a text file the producer appends one
// line to per frame, "<index> <nanoseconds>", the index counting frames of the stream
// from 0 and the time on the host's steady clock (CLOCK_MONOTONIC, which every process
// of a host shares, as V4L2 buffer stamps are), written before the frame itself. It is
// what a V4L2 buffer's timestamp is to a device: when the frame was exposed, not when
// it arrived.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace eyehand::rig::camera {

// Longest line and latest stamp a stamps file may hold: a line is two integers, and a
// steady clock counts from boot (1e18 ns is 31 years of uptime).
inline constexpr std::size_t kMaxStampLineBytes = 64;
inline constexpr std::int64_t kMaxStampNs = 1'000'000'000'000'000'000;

// Parses one line "<index> <ns>"; returns "" or what is wrong (the line quoted, cut and
// escaped), for a line that is not two integers separated by spaces, is longer than
// kMaxStampLineBytes, or whose stamp is outside (0, kMaxStampNs].
std::string parse_stamp_line(const std::string& line, std::uint64_t& index, std::int64_t& ns);

class FrameStampReader {
 public:
  // Opens the file; throws std::runtime_error naming it when it cannot be read or is
  // not a regular file (a FIFO would block every read past the timeout).
  explicit FrameStampReader(std::filesystem::path path);
  ~FrameStampReader();
  FrameStampReader(const FrameStampReader&) = delete;
  FrameStampReader& operator=(const FrameStampReader&) = delete;

  // The stamp of frame `index` (ns), waiting up to `timeout_s` for its line. Returns
  // false with `why` set when the line does not come, the file skips or repeats an
  // index, a line is not two integers (parse_stamp_line), or a stamp does not increase.
  bool stamp_of(std::uint64_t index, double timeout_s, std::int64_t& ns, std::string& why);

  const std::filesystem::path& path() const { return path_; }

 private:
  bool next_line(std::string& line);  // a whole line, if one has arrived

  std::filesystem::path path_;
  int fd_ = -1;
  std::string buffer_;
  long line_number_ = 0;
  std::optional<std::int64_t> last_ns_;
};

}  // namespace eyehand::rig::camera

// The digital twin's camera: stereo frames, side by side, as a stream the opencv camera
// backend opens like a device. A Unix-domain socket carries encoded images back to back
// (what FFmpeg's mjpeg and bmp_pipe demuxers read; FFmpeg opens it as unix:PATH); a text
// file beside it carries each frame's stamp (rig/backends/camera/frame_stamps.h),
// written before the frame. A socket, not a named pipe: a pipe's writer cannot tell one
// reader from the next, so a reader that comes after another would start mid-frame.
//
// A thread serves one reader at a time, as a camera device does: it accepts a
// connection, restarts the stamps file and the frame index for it, and sends the newest
// published frame; a frame published while the previous one is still going out replaces
// it (a camera drops frames the host does not take; publish() never blocks the
// simulation). Another connection while one is served is closed at once. When the reader
// goes away the thread waits for the next one.
#pragma once

#include <opencv2/core.hpp>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace eyehand::twin {

enum class StreamFormat {
  kMjpeg,  // JPEG frames (what UVC cameras send): lossy, ~no added latency
  kBmp,    // uncompressed BMP frames: lossless, about one frame of added latency
};

// "mjpeg" or "bmp"; throws std::invalid_argument naming the value otherwise.
StreamFormat stream_format_from_name(const std::string& name);
std::string stream_format_name(StreamFormat format);

struct FrameStreamOptions {
  StreamFormat format = StreamFormat::kMjpeg;
  int jpeg_quality = 95;  // 1..100
};

struct FrameStreamStats {
  std::uint64_t published = 0;    // frames handed to publish()
  std::uint64_t sent = 0;         // frames written to a reader
  std::uint64_t replaced = 0;     // published but replaced by a newer one before going out
  std::uint64_t connections = 0;  // readers served so far
};

class FrameStreamServer {
 public:
  // Listens on a socket at `socket` (replacing a socket left there) and starts serving.
  // Throws std::runtime_error naming the path.
  FrameStreamServer(std::filesystem::path socket, std::filesystem::path stamps, FrameStreamOptions options);
  // Stops the thread and removes the socket and the stamps file.
  ~FrameStreamServer();
  FrameStreamServer(const FrameStreamServer&) = delete;
  FrameStreamServer& operator=(const FrameStreamServer&) = delete;

  // A frame (8-bit BGR, both eyes side by side) exposed at `stamp_ns` on the steady clock.
  void publish(const cv::Mat& side_by_side, std::int64_t stamp_ns);

  // What the opencv backend's source: and ffmpeg_options take to open this stream.
  std::string url() const { return "unix:" + socket_.string(); }
  std::string ffmpeg_options() const;
  FrameStreamStats stats() const;
  // The first error of the writer thread ("" while none): the stream has stopped.
  std::string error() const;

 private:
  struct Frame {
    cv::Mat image;
    std::int64_t stamp_ns = 0;
  };
  void serve();
  void serve_one_reader(int fd);
  bool send(int fd, const std::uint8_t* data, std::size_t size);
  void fail(const std::string& error);

  std::filesystem::path socket_, stamps_;
  int listener_ = -1;
  FrameStreamOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Frame> mailbox_;
  FrameStreamStats stats_;
  std::string error_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace eyehand::twin

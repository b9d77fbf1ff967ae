#include "tools/twin/frame_stream.h"

#include "model/image_files/image_files.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

namespace eyehand::twin {
namespace fs = std::filesystem;

namespace {
// Bytes of a JPEG sent ahead of their frame: SOI and the start of the JFIF and
// quantisation segments, the same in every frame of one size and quality. FFmpeg's
// mjpeg parser ends a frame only when it sees the next one begin; with these sent right
// after a frame, the reader decodes it without waiting for the next.
constexpr std::size_t kJpegAhead = 64;

std::string system_error(const std::string& what) { return what + ": " + std::strerror(errno); }
}  // namespace

StreamFormat stream_format_from_name(const std::string& name) {
  if (name == "mjpeg") return StreamFormat::kMjpeg;
  if (name == "bmp") return StreamFormat::kBmp;
  throw std::invalid_argument("unknown stream format '" + name + "' (mjpeg, bmp)");
}

std::string stream_format_name(StreamFormat format) { return format == StreamFormat::kMjpeg ? "mjpeg" : "bmp"; }

FrameStreamServer::FrameStreamServer(fs::path socket, fs::path stamps, FrameStreamOptions options)
    : socket_(std::move(socket)), stamps_(std::move(stamps)), options_(options) {
  if (options_.jpeg_quality < 1 || options_.jpeg_quality > 100)
    throw std::invalid_argument("jpeg_quality: " + std::to_string(options_.jpeg_quality) + " is not in 1..100");
  const std::string name = "camera stream " + socket_.string();
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (socket_.string().size() >= sizeof addr.sun_path)
    throw std::runtime_error(name + ": the path is longer than a socket's " + std::to_string(sizeof addr.sun_path - 1) +
                             " characters; choose a shorter folder");
  std::error_code ec;
  const auto status = fs::symlink_status(socket_, ec);
  if (fs::exists(status)) {
    if (!fs::is_socket(status)) throw std::runtime_error(name + ": exists and is not a socket; not replacing it");
    fs::remove(socket_, ec);
  }
  std::strcpy(addr.sun_path, socket_.c_str());
  listener_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (listener_ < 0 || ::bind(listener_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(listener_, 4) != 0) {
    const std::string why = system_error(name);
    if (listener_ >= 0) ::close(listener_);
    throw std::runtime_error(why);
  }
  thread_ = std::thread([this] { serve(); });
}

FrameStreamServer::~FrameStreamServer() {
  stop_ = true;
  wake_.notify_all();
  thread_.join();
  ::close(listener_);
  std::error_code ec;
  fs::remove(socket_, ec);
  fs::remove(stamps_, ec);
}

void FrameStreamServer::publish(const cv::Mat& side_by_side, std::int64_t stamp_ns) {
  std::lock_guard lock(mutex_);
  ++stats_.published;
  if (mailbox_) ++stats_.replaced;
  mailbox_ = Frame{side_by_side.clone(), stamp_ns};
  wake_.notify_one();
}

std::string FrameStreamServer::ffmpeg_options() const {
  // No fflags;nobuffer: it would drop the frame read while probing, and the stamps count
  // frames from the first.
  const std::string demuxer = options_.format == StreamFormat::kMjpeg ? "mjpeg" : "bmp_pipe";
  return "input_format;" + demuxer + "|probesize;32|analyzeduration;0";
}

FrameStreamStats FrameStreamServer::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

std::string FrameStreamServer::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

void FrameStreamServer::fail(const std::string& error) {
  std::lock_guard lock(mutex_);
  if (error_.empty()) error_ = error;
}

void FrameStreamServer::serve() {
  while (!stop_ && error().empty()) {
    pollfd p{listener_, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    const int fd = ::accept4(listener_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
    if (fd < 0) continue;  // the caller went away before being accepted
    // A small send buffer: frames do not queue up in the socket (the reader would get
    // them late, one tick per queued frame); one that is not taken is replaced by the
    // next in the mailbox instead, as a camera's own buffer overwrites an unread frame.
    const int buffer = 16 * 1024;  // the kernel doubles it
    ::setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &buffer, sizeof buffer);
    {
      std::lock_guard lock(mutex_);
      ++stats_.connections;
      mailbox_.reset();  // the new reader's first frame is the next one exposed
    }
    serve_one_reader(fd);
    ::close(fd);
  }
}

bool FrameStreamServer::send(int fd, const std::uint8_t* data, std::size_t size) {
  while (size > 0) {
    if (stop_) return false;
    const ssize_t n = ::send(fd, data, size, MSG_NOSIGNAL);
    if (n > 0) {
      data += n;
      size -= static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return false;  // EPIPE, ECONNRESET: the reader left
    pollfd p{fd, POLLOUT, 0};
    ::poll(&p, 1, 100);
  }
  return true;
}

void FrameStreamServer::serve_one_reader(int fd) {
  // A fresh stamps file for this reader, renamed into place so that no reader ever sees
  // the last reader's lines.
  const fs::path partial = stamps_.string() + ".partial";
  const int stamps_fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (stamps_fd < 0 || ::rename(partial.c_str(), stamps_.c_str()) != 0) {
    fail(system_error("frame stamps " + stamps_.string()));
    if (stamps_fd >= 0) ::close(stamps_fd);
    return;
  }
  std::uint64_t index = 0;
  std::vector<std::uint8_t> bytes, ahead;
  while (!stop_) {
    // A camera has one reader: a second caller is turned away at once.
    if (const int extra = ::accept4(listener_, nullptr, nullptr, SOCK_CLOEXEC); extra >= 0) ::close(extra);
    // A reader that closed its end: poll says so even with nothing to send.
    pollfd hangup{fd, POLLRDHUP, 0};
    if (::poll(&hangup, 1, 0) > 0 && (hangup.revents & (POLLRDHUP | POLLHUP | POLLERR))) break;
    Frame frame;
    {
      std::unique_lock lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(100), [&] { return stop_ || mailbox_.has_value(); });
      if (!mailbox_) continue;
      frame = std::move(*mailbox_);
      mailbox_.reset();
    }
    if (options_.format == StreamFormat::kMjpeg) {
      eyehand::encode_image(".jpg", frame.image, bytes, {cv::IMWRITE_JPEG_QUALITY, options_.jpeg_quality});
    } else {
      eyehand::encode_image(".bmp", frame.image, bytes);
    }
    if (!ahead.empty() && (bytes.size() < ahead.size() || !std::equal(ahead.begin(), ahead.end(), bytes.begin()))) {
      fail("camera stream " + socket_.string() + ": a frame's header differs from the one sent ahead of it");
      break;
    }
    const std::string line = std::to_string(index) + " " + std::to_string(frame.stamp_ns) + "\n";
    if (::write(stamps_fd, line.data(), line.size()) != static_cast<ssize_t>(line.size())) {
      fail(system_error("frame stamps " + stamps_.string()));
      break;
    }
    if (!send(fd, bytes.data() + ahead.size(), bytes.size() - ahead.size())) break;
    if (options_.format == StreamFormat::kMjpeg) {
      ahead.assign(bytes.begin(), bytes.begin() + static_cast<long>(std::min(kJpegAhead, bytes.size())));
      if (!send(fd, ahead.data(), ahead.size())) break;
    }
    ++index;
    std::lock_guard lock(mutex_);
    ++stats_.sent;
  }
  ::close(stamps_fd);
}

}  // namespace eyehand::twin

// What the viewer shows, handed from the thread that drives the rig to the threads that
// serve it: the newest state (as its JSON text) and the newest image of every camera.
// The driving thread publishes and never waits for a viewer; each stream waits for what
// is newer than what it sent last, and every wait ends when the feed is closed.
#pragma once

#include <opencv2/core.hpp>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace eyehand::serve {

// One camera image, JPEG-encoded once on first demand (by the first stream that sends it,
// not by the driving thread).
class FeedImage {
 public:
  FeedImage(cv::Mat bgr, std::uint64_t sequence) : bgr_(std::move(bgr)), sequence_(sequence) {}
  std::uint64_t sequence() const { return sequence_; }
  const cv::Mat& bgr() const { return bgr_; }
  // Throws std::runtime_error when OpenCV cannot encode the image.
  const std::string& jpeg() const;

 private:
  cv::Mat bgr_;
  std::uint64_t sequence_;
  mutable std::once_flag encoded_;
  mutable std::string jpeg_;
};

class LiveFeed {
 public:
  // The state message (JSON text) that replaces the previous one.
  void publish_state(std::string json);
  // The newest image of `camera` (8-bit BGR; the feed keeps this Mat, so pass a clone of a
  // buffer that will be reused). Throws std::invalid_argument for an empty image.
  void publish_image(const std::string& camera, cv::Mat bgr);

  // Waits up to `timeout` for a state newer than `seen`; on one, sets `json` and `seen`
  // and returns true. False on timeout or when closed (then `closed()` says which).
  bool wait_state(std::uint64_t& seen, std::string& json, std::chrono::milliseconds timeout);
  // The same for `camera`'s images (sequence 0: nothing sent yet).
  bool wait_image(const std::string& camera, std::uint64_t& seen, std::shared_ptr<const FeedImage>& image,
                  std::chrono::milliseconds timeout);
  // The newest state, "" before the first.
  std::string state() const;

  // Ends every wait now and every later one at once; publishing does nothing afterwards.
  void close();
  bool closed() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  bool closed_ = false;
  std::uint64_t state_sequence_ = 0;
  std::string state_;
  std::map<std::string, std::shared_ptr<const FeedImage>> images_;
  std::uint64_t image_sequence_ = 0;  // one counter over every camera
};

}  // namespace eyehand::serve

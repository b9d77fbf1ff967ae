#include "tools/serve/live_feed.h"

#include "model/image_files/image_files.h"

#include <stdexcept>
#include <vector>

namespace eyehand::serve {

const std::string& FeedImage::jpeg() const {
  std::call_once(encoded_, [this] {
    std::vector<unsigned char> bytes;
    // Quality 85: a 640 x 480 frame in ~30 kB, small enough for 25 frames/s per eye over an
    // SSH tunnel, with LEDs still sharp.
    if (!eyehand::encode_image(".jpg", bgr_, bytes, {cv::IMWRITE_JPEG_QUALITY, 85})) {
      throw std::runtime_error("viewer: OpenCV could not encode a " + std::to_string(bgr_.cols) + " x " +
                               std::to_string(bgr_.rows) + " image as JPEG");
    }
    jpeg_.assign(bytes.begin(), bytes.end());
  });
  return jpeg_;
}

void LiveFeed::publish_state(std::string json) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    state_ = std::move(json);
    ++state_sequence_;
  }
  changed_.notify_all();
}

void LiveFeed::publish_image(const std::string& camera, cv::Mat bgr) {
  if (bgr.empty()) throw std::invalid_argument("viewer: camera '" + camera + "' published an empty image");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    images_[camera] = std::make_shared<const FeedImage>(std::move(bgr), ++image_sequence_);
  }
  changed_.notify_all();
}

bool LiveFeed::wait_state(std::uint64_t& seen, std::string& json, std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!changed_.wait_for(lock, timeout, [&] { return closed_ || state_sequence_ > seen; }) || closed_) return false;
  seen = state_sequence_;
  json = state_;
  return true;
}

bool LiveFeed::wait_image(const std::string& camera, std::uint64_t& seen, std::shared_ptr<const FeedImage>& image,
                          std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  auto newer = [&] {
    const auto it = images_.find(camera);
    return it != images_.end() && it->second->sequence() > seen;
  };
  if (!changed_.wait_for(lock, timeout, [&] { return closed_ || newer(); }) || closed_) return false;
  image = images_.at(camera);
  seen = image->sequence();
  return true;
}

std::string LiveFeed::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}

void LiveFeed::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

bool LiveFeed::closed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return closed_;
}

}  // namespace eyehand::serve

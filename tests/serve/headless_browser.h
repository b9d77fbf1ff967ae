// Headless Chromium driven through the DevTools protocol over pipes (--remote-debugging-pipe:
// NUL-terminated JSON messages on file descriptors 3 and 4), for the viewer's browser test:
// load a page, run the page's own script, take a screenshot. No WebSocket is needed.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>

namespace eyehand::testing {

class HeadlessBrowser {
 public:
  // Starts `chromium` (Debian's, software WebGL) with a fresh profile in `profile_dir` and a
  // `width` x `height` viewport, and returns while it starts up: the first call attaches
  // to its page. Throws std::runtime_error when it cannot be started; a call throws when it
  // does not answer within 30 s.
  HeadlessBrowser(const std::filesystem::path& profile_dir, int width, int height);
  // Kills the browser's process group.
  ~HeadlessBrowser();
  HeadlessBrowser(const HeadlessBrowser&) = delete;
  HeadlessBrowser& operator=(const HeadlessBrowser&) = delete;

  // Loads `url` and returns when its load event fired. Throws on a timeout.
  void navigate(const std::string& url, std::chrono::milliseconds timeout);
  // The value of a JavaScript expression in the page (a promise is awaited), as JSON.
  // Throws std::runtime_error with the page's exception text, or on a timeout.
  nlohmann::json evaluate(const std::string& expression, std::chrono::milliseconds timeout = std::chrono::seconds(10));
  // The viewport as a BGR image of width x height.
  cv::Mat screenshot();

 private:
  nlohmann::json call(const std::string& method, const nlohmann::json& params, std::chrono::milliseconds timeout,
                      bool in_page = true);
  // The next message; throws on a timeout or when the browser went away.
  nlohmann::json receive(std::chrono::steady_clock::time_point deadline);
  void wait_event(const std::string& method, std::chrono::milliseconds timeout);
  void attach();  // once: to the page chromium opened

  pid_t pid_ = -1;
  int to_browser_ = -1, from_browser_ = -1;
  int next_id_ = 1;
  int width_ = 0, height_ = 0;
  std::string session_;
  std::string pending_;                 // bytes read past the last message
  std::vector<nlohmann::json> events_;  // events read while waiting for a reply
};

}  // namespace eyehand::testing

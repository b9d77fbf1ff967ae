// A progress bar for long runs: drawn on a terminal (stderr is a TTY), silent otherwise.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace eyehand::protocols {

class ProgressBar {
 public:
  // `total` units of work; `label` is printed before the bar. Draws nothing unless
  // stderr is a terminal, so logs and CI output stay clean.
  ProgressBar(std::string label, std::int64_t total);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // Sets the amount done; redraws at most ~10 times a second.
  void update(std::int64_t done, const std::string& status = "");
  void finish();

  static bool enabled();  // stderr is a terminal

 private:
  void draw(const std::string& status);
  std::string label_;
  std::int64_t total_, done_ = 0;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace eyehand::protocols

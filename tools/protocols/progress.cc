#include "tools/protocols/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace eyehand::protocols {

bool ProgressBar::enabled() { return isatty(STDERR_FILENO) == 1; }

ProgressBar::ProgressBar(std::string label, std::int64_t total)
    : label_(std::move(label)), total_(std::max<std::int64_t>(total, 1)),
      start_(std::chrono::steady_clock::now()), last_draw_(start_ - std::chrono::seconds(1)) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(std::int64_t done, const std::string& status) {
  done_ = std::clamp<std::int64_t>(done, 0, total_);
  const auto now = std::chrono::steady_clock::now();
  if (done_ < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(status);
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  if (!enabled()) return;
  done_ = total_;
  draw("");
  std::fputc('\n', stderr);
}

void ProgressBar::draw(const std::string& status) {
  if (!enabled()) return;
  constexpr int kWidth = 30;
  const double fraction = static_cast<double>(done_) / static_cast<double>(total_);
  const int filled = static_cast<int>(fraction * kWidth);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
  std::string bar(filled, '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r%-22s [%s] %3d%%  %6.1fs left  %-24s", label_.c_str(), bar.c_str(),
               static_cast<int>(fraction * 100), eta, status.c_str());
  std::fflush(stderr);
}

}  // namespace eyehand::protocols

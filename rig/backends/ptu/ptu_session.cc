#include "rig/backends/ptu/ptu_session.h"

#include <chrono>
#include <stdexcept>

namespace eyehand::rig::ptu {

using Clock = std::chrono::steady_clock;

namespace {
std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}
std::string printable(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\r') out += "\\r";
    else if (c == '\n') out += "\\n";
    else if (c >= 32 && c < 127) out += c;
    else {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", static_cast<unsigned char>(c));
      out += b;
    }
  }
  return out;
}
}  // namespace

Session::Session(SessionOptions options) : options_(std::move(options)) {
  try {
    port_ = std::make_unique<serial::SerialPort>(options_.port, options_.baud);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("PTU: ") + e.what());
  }
  // A unit opened while it boots, or with half a line in its buffer, can miss a command
  // of the set-up: try the whole set-up three times before reporting the last failure.
  for (int attempt = 1;; ++attempt) {
    try {
      setup(true);
      break;
    } catch (const std::runtime_error&) {
      if (attempt == 3) throw;
    }
  }
}

Session::~Session() {
  stop_ = true;
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Session::start() {
  if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
}

bool Session::converse(const std::string& text, int replies, std::vector<Reply>& out, std::string& error) {
  out.clear();
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.timeout_s));
  const serial::IoResult w = port_->write_all(text, deadline);
  if (w != serial::IoResult::kOk) {
    error = "cannot send '" + printable(text) + "': " + serial::io_result_name(w) +
            (port_->last_error().empty() ? "" : " (" + port_->last_error() + ")");
    if (w == serial::IoResult::kClosed) port_->close();
    return false;
  }
  std::vector<std::uint8_t> chunk;
  while (static_cast<int>(out.size()) < replies) {
    if (auto r = reader_.next()) {
      if (r->kind == Reply::Kind::kAlert) {
        fault(std::string("the unit reported a limit hit on ") + (r->text == "P" ? "pan" : "tilt") + " (!" + r->text + ")", false);
      } else if (r->kind == Reply::Kind::kBanner) {
        banner_seen_ = true;
        fault("the unit printed its power-up banner mid-run ('" + printable(r->text) +
                  "'): it was reset, its set-up is being restored and its axes recalibrated", false);
      } else {
        out.push_back(*r);
      }
      continue;
    }
    chunk.clear();
    const serial::IoResult rr = port_->read_some(chunk, deadline);
    if (rr == serial::IoResult::kOk) {
      reader_.feed(std::string_view(reinterpret_cast<const char*>(chunk.data()), chunk.size()));
      continue;
    }
    error = rr == serial::IoResult::kClosed
                ? "port closed while waiting for the reply to '" + printable(text) + "' (" + port_->last_error() + ")"
                : "no reply to '" + printable(text) + "' within " + std::to_string(options_.timeout_s) + " s" +
                      (reader_.buffered() ? " (partial: '" + printable(std::string(reader_.buffered(), '?')) + "')" : "");
    if (rr == serial::IoResult::kClosed) port_->close();
    return false;
  }
  return true;
}

void Session::setup(bool first) {
  reader_.clear();
  port_->discard_input();
  std::vector<Reply> r;
  std::string error;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error("PTU on '" + options_.port + "' at " + std::to_string(options_.baud) + " baud: " + what);
  };
  auto ok = [&](const std::string& cmd) {
    if (!converse(cmd, 1, r, error)) fail(error);
    if (r[0].kind != Reply::Kind::kOk) fail("'" + cmd + "' refused: " + r[0].text);
  };
  // The set-up of the ROS driver: terse feedback, no echo, independent position control.
  // A unit fresh from power-up echoes and answers verbosely until then: the reader
  // takes echo and words in its stride.
  ok("FT ");
  ok("ED ");
  ok("CI ");
  // Immediate position execution: a unit left in slaved mode (S) would hold every goal
  // until an A, and the head would not move.
  ok("I ");
  const char axes[2] = {'P', 'T'};
  for (int a = 0; a < 2; ++a) {
    if (options_.speed[a] > 0) ok(command(std::string(1, axes[a]) + "S", options_.speed[a]));
    if (options_.acceleration[a] > 0) ok(command(std::string(1, axes[a]) + "A", options_.acceleration[a]));
  }
  if (!first) return;
  auto number = [&](const std::string& cmd) {
    if (!converse(cmd, 1, r, error)) fail(error);
    const auto v = reply_number(r[0]);
    if (!v) fail("'" + cmd + "' gave no number: '" + printable(r[0].text) + "'");
    return *v;
  };
  auto count = [&](const std::string& cmd) {
    if (!converse(cmd, 1, r, error)) fail(error);
    const auto v = reply_count(r[0]);
    if (!v) fail("'" + cmd + "' gave no count (a whole number within +-" + std::to_string(kMaxCount) + "): '" + printable(r[0].text) + "'");
    return *v;
  };
  if (converse("V ", 1, r, error) && r[0].kind == Reply::Kind::kOk) {
    info_.version = r[0].text;
  } else {
    // The version is optional, but a late answer to V would be taken for the answer
    // to PR below ("'PR ' gave no number: 'Pan-Tilt Controller ...'" on a loaded
    // machine): drop whatever is still on its way, as the loop does after a failure.
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (port_->is_open()) port_->discard_input();
    reader_.clear();
  }
  for (int a = 0; a < 2; ++a) {
    const std::string x(1, axes[a]);
    info_.resolution_arcsec[a] = number(x + "R ");
    if (!(info_.resolution_arcsec[a] > 0)) fail(x + "R gave resolution " + std::to_string(info_.resolution_arcsec[a]) + " arcsec/count");
    info_.min_counts[a] = count(x + "N ");
    info_.max_counts[a] = count(x + "X ");
    info_.max_speed[a] = count(x + "U ");
    if (info_.min_counts[a] > info_.max_counts[a]) fail(x + "N > " + x + "X");
  }
  // One measurement before anything is commanded.
  if (!converse("PP TP ", 2, r, error)) fail(error);
  for (int a = 0; a < 2; ++a) {
    const auto v = reply_number(r[a]);
    if (!v) fail("position query gave '" + printable(r[a].text) + "'");
    sample_.counts[a] = *v;
  }
  sample_.stamp_ns = sample_.sent_ns = now_ns();
  sample_.sequence = 1;
}

void Session::fault(const std::string& message, bool lasting) {
  std::lock_guard lock(mutex_);
  (lasting ? lasting_ : event_) = message;
}

void Session::set_goal(long pan, long tilt) {
  std::lock_guard lock(mutex_);
  if (!halted_) goal_ = std::array<long, 2>{pan, tilt};
}

void Session::resume() {
  std::lock_guard lock(mutex_);
  halted_ = false;
}

Status Session::halt(double timeout_s) {
  std::unique_lock lock(mutex_);
  const std::uint64_t before = halts_sent_;
  halt_requested_ = true;
  halted_ = true;
  goal_.reset();
  if (!thread_.joinable()) {
    lock.unlock();
    std::vector<Reply> r;
    std::string error;
    const bool sent = converse("H ", 1, r, error);
    return sent ? Status::ok() : Status(StatusCode::kDeviceError, "PTU on '" + options_.port + "': halt: " + error);
  }
  if (!cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return halts_sent_ > before || stop_; })) {
    return {StatusCode::kDeviceError, "PTU on '" + options_.port + "': halt (H) not acknowledged within " + std::to_string(timeout_s) + " s"};
  }
  if (!halt_error_.empty()) return {StatusCode::kDeviceError, "PTU on '" + options_.port + "': halt: " + halt_error_};
  return Status::ok();
}

Status Session::latest(Sample& out) {
  std::lock_guard lock(mutex_);
  out = sample_;
  const std::string where = "PTU on '" + options_.port + "': ";
  if (!event_.empty()) {
    Status s(StatusCode::kDeviceError, where + event_);
    event_.clear();
    return s;
  }
  if (!lasting_.empty()) return {StatusCode::kDeviceError, where + lasting_};
  return Status::ok();
}

bool Session::wait_for_sample(std::int64_t since_ns, double timeout_s) {
  std::unique_lock lock(mutex_);
  return cv_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                      [&] { return stop_ || finished_attempt_ns_ >= since_ns; }) &&
         sample_.sent_ns >= since_ns;
}

void Session::run() {
  std::vector<Reply> r;
  std::string error;
  bool need_setup = false;
  while (!stop_) {
    const std::int64_t attempt = now_ns();
    if (!port_->is_open()) {
      try {
        port_->reopen();
        need_setup = true;
      } catch (const std::exception& e) {
        {
          std::lock_guard lock(mutex_);
          lasting_ = std::string("disconnected, reopening: ") + e.what();
          finished_attempt_ns_ = attempt;
        }
        cv_.notify_all();
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        continue;
      }
    }
    if (need_setup || banner_seen_) {
      banner_seen_ = false;
      try {
        setup(false);
        need_setup = false;
        std::lock_guard lock(mutex_);
        sent_goal_.reset();  // the unit forgot where it was going
      } catch (const std::exception& e) {
        {
          std::lock_guard lock(mutex_);
          lasting_ = e.what();
          finished_attempt_ns_ = attempt;
        }
        cv_.notify_all();
        need_setup = true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        continue;
      }
    }
    bool halt = false;
    {
      std::lock_guard lock(mutex_);
      halt = halt_requested_;
    }
    if (halt) {
      // Before anything else: the unit decelerates and stays where it stops.
      const bool sent = converse("H ", 1, r, error);
      {
        std::lock_guard lock(mutex_);
        halt_requested_ = false;
        halt_error_ = sent ? (r[0].kind == Reply::Kind::kOk ? "" : "refused: " + r[0].text) : error;
        sent_goal_.reset();
        ++halts_sent_;
      }
      cv_.notify_all();
    }
    std::optional<std::array<long, 2>> goal;
    {
      std::lock_guard lock(mutex_);
      if (goal_ && goal_ != sent_goal_) goal = goal_;
    }
    bool good = true;
    if (goal) {
      const std::string cmd = position_command(Axis::kPan, (*goal)[0]) + position_command(Axis::kTilt, (*goal)[1]);
      if (!converse(cmd, 2, r, error)) {
        good = false;
      } else {
        for (const Reply& x : r) {
          if (x.kind == Reply::Kind::kError) fault("'" + printable(cmd) + "' refused: " + x.text, false);
        }
        std::lock_guard lock(mutex_);
        sent_goal_ = goal;
      }
    }
    const std::int64_t sent = now_ns();
    if (good && converse("PP TP ", 2, r, error)) {
      const std::int64_t got = now_ns();
      const auto pan = reply_number(r[0]), tilt = reply_number(r[1]);
      if (pan && tilt) {
        std::lock_guard lock(mutex_);
        sample_.counts[0] = *pan;
        sample_.counts[1] = *tilt;
        sample_.sent_ns = sent;
        sample_.stamp_ns = sent + (got - sent) / 2;
        ++sample_.sequence;
        lasting_.clear();
      } else {
        good = false;
        error = "unreadable position reply '" + printable(r[0].text) + "', '" + printable(r[1].text) + "'";
      }
    } else {
      good = false;
    }
    if (!good) {
      {
        std::lock_guard lock(mutex_);
        lasting_ = error;
      }
      // Whatever is still on the way belongs to the failed exchange.
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (port_->is_open()) port_->discard_input();
      reader_.clear();
    }
    {
      std::lock_guard lock(mutex_);
      finished_attempt_ns_ = attempt;
    }
    cv_.notify_all();
  }
}

}  // namespace eyehand::rig::ptu

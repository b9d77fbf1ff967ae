#include "rig/emulators/serial_emulator.h"

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <poll.h>
#include <stdexcept>
#include <termios.h>
#include <unistd.h>

namespace eyehand::rig::emulators {

namespace {
// The rate the host set on its side of the pseudo-terminal (a pty pair shares one
// termios); `fallback` when it cannot be read.
unsigned line_baud(int master, unsigned fallback) {
  termios t{};
  if (::tcgetattr(master, &t) != 0) return fallback;
  static constexpr std::pair<speed_t, unsigned> kRates[] = {
      {B300, 300},         {B600, 600},         {B1200, 1200},       {B2400, 2400},       {B4800, 4800},
      {B9600, 9600},       {B19200, 19200},     {B38400, 38400},     {B57600, 57600},     {B115200, 115200},
      {B230400, 230400},   {B460800, 460800},   {B500000, 500000},   {B576000, 576000},   {B921600, 921600},
      {B1000000, 1000000}, {B2000000, 2000000}, {B3000000, 3000000}, {B4000000, 4000000}};
  const speed_t s = ::cfgetospeed(&t);
  for (const auto& [code, rate] : kRates)
    if (code == s) return rate;
  return fallback;
}
}  // namespace

void EmulatorFaults::validate() const {
  auto prob = [](double p, const char* name) {
    if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument(std::string("emulator fault ") + name + " = " + std::to_string(p) + ": expected a probability in [0, 1]");
  };
  prob(drop_probability, "drop_probability");
  prob(garble_probability, "garble_probability");
  if (!(late_reply_s >= 0.0)) throw std::invalid_argument("emulator fault late_reply_s = " + std::to_string(late_reply_s) + ": expected >= 0 s");
  if (!(alert_period_s >= 0.0)) throw std::invalid_argument("emulator fault alert_period_s = " + std::to_string(alert_period_s) + ": expected >= 0 s");
}

SerialEmulator::SerialEmulator(std::unique_ptr<DeviceModel> model, EmulatorOptions options)
    : model_(std::move(model)), options_(std::move(options)), rng_(options_.seed) {
  options_.faults.validate();
  if (options_.baud == 0) throw std::invalid_argument("emulator baud rate 0: expected bit/s > 0");
  line_baud_ = options_.baud;
  std::string templ = (std::filesystem::temp_directory_path() / "eyehand_emulator_XXXXXX").string();
  if (!::mkdtemp(templ.data())) throw std::runtime_error(std::string("emulator: mkdtemp failed: ") + std::strerror(errno));
  dir_ = templ;
  link_ = dir_ / "tty";
  try {
    pty_ = std::make_unique<PseudoTerminal>();
    relink();
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
    throw;
  }
  thread_ = std::thread([this] { serve(); });
}

SerialEmulator::~SerialEmulator() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  pty_.reset();
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

double SerialEmulator::now_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string SerialEmulator::pty_path() const {
  std::lock_guard lock(mutex_);
  return pty_ ? pty_->slave_path() : std::string();
}

void SerialEmulator::relink() {
  const std::filesystem::path tmp = dir_ / "tty.new";
  std::error_code ec;
  std::filesystem::remove(tmp, ec);
  std::filesystem::create_symlink(pty_->slave_path(), tmp);
  std::filesystem::rename(tmp, link_);  // atomic: the path always names a device
}

void SerialEmulator::set_faults(const EmulatorFaults& faults) {
  faults.validate();
  std::lock_guard lock(mutex_);
  options_.faults = faults;
  next_alert_s_ = now_s() + faults.alert_period_s;
}

EmulatorFaults SerialEmulator::faults() const {
  std::lock_guard lock(mutex_);
  return options_.faults;
}

void SerialEmulator::power_cycle() {
  std::lock_guard lock(mutex_);
  outbox_.clear();
  const double t = now_s();
  line_free_s_ = t;
  queue_reply(model_->power_up(t), t, line_baud_);
}

void SerialEmulator::disconnect() {
  std::lock_guard lock(mutex_);
  outbox_.clear();
  // The path goes with the device, as /dev/ttyUSB0 does when its cable is pulled. Left in
  // place it would name the closed pty's number, which the kernel hands to the next pty
  // opened on the machine: a backend reopening it would talk to another process's device.
  std::error_code ec;
  std::filesystem::remove(link_, ec);
  pty_.reset();
}

void SerialEmulator::reconnect() {
  std::lock_guard lock(mutex_);
  if (pty_) return;
  pty_ = std::make_unique<PseudoTerminal>();
  relink();
}

bool SerialEmulator::connected() const {
  std::lock_guard lock(mutex_);
  return pty_ != nullptr;
}

void SerialEmulator::queue_reply(std::string bytes, double earliest_s, unsigned baud) {
  if (bytes.empty()) return;
  const EmulatorFaults& f = options_.faults;
  std::string sent;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> byte(1, 255);
  for (char c : bytes) {
    if (f.drop_probability > 0 && u(rng_) < f.drop_probability) continue;
    if (f.garble_probability > 0 && u(rng_) < f.garble_probability) c = static_cast<char>(c ^ byte(rng_));
    sent.push_back(c);
  }
  const double byte_s = 10.0 / baud;
  // A late unit answers late, but its lateness does not pile up from one command to the next.
  const double start = std::max(earliest_s + f.late_reply_s, line_free_s_);
  const double due = start + byte_s * static_cast<double>(bytes.size());
  line_free_s_ = due;
  if (!sent.empty()) outbox_.push_back({due, std::move(sent)});
}

void SerialEmulator::serve() {
  char buf[512];
  while (!stop_) {
    int fd = -1;
    {
      std::lock_guard lock(mutex_);
      if (pty_) fd = pty_->master();
    }
    if (fd < 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    pollfd p{fd, POLLIN, 0};
    // Short: the outbox is flushed on this cadence too (wire-time resolution ~1 ms).
    ::poll(&p, 1, 1);
    std::lock_guard lock(mutex_);
    if (!pty_ || pty_->master() != fd) continue;
    const double t = now_s();
    model_->advance(t);
    std::string in;
    for (;;) {
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n <= 0) break;
      in.append(buf, static_cast<std::size_t>(n));
    }
    if (!in.empty()) {
      received_ += in.size();
      line_baud_ = line_baud(fd, options_.baud);
      std::string reply = model_->receive(in, t, line_baud_);
      const double arrived = t + 10.0 / line_baud_ * static_cast<double>(in.size());
      if (!options_.faults.no_reply) queue_reply(std::move(reply), arrived + model_->reply_delay_s(), line_baud_);
    }
    if (options_.faults.alert_period_s > 0 && t >= next_alert_s_) {
      next_alert_s_ = t + options_.faults.alert_period_s;
      queue_reply(model_->alert(t), t, line_baud_);
    }
    while (!outbox_.empty() && outbox_.front().due_s <= t) {
      std::string& out = outbox_.front().bytes;
      const ssize_t n = ::write(fd, out.data(), out.size());
      if (n < 0) break;  // full or gone: try again next round
      out.erase(0, static_cast<std::size_t>(n));
      if (!out.empty()) break;
      outbox_.pop_front();
    }
  }
}

}  // namespace eyehand::rig::emulators

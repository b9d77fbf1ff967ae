// eyehand emulate ptu|dynamixel: an emulated device on a pseudo-terminal for people
// without the hardware. Prints the device path a rig file's "port:" takes and serves
// the real protocol until interrupted (Ctrl-C, SIGTERM).
#include "tools/eyehand/cli_ranges.h"
#include "tools/eyehand/command.h"

#include "rig/emulators/dynamixel_emulator.h"
#include "rig/emulators/ptu_emulator.h"

#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <pthread.h>

namespace {

using namespace eyehand::rig::emulators;

struct EmulateOptions {
  std::string device;
  unsigned baud = 0;  // 0: the device's default (PTU 9600, Dynamixel 1000000)
  std::uint64_t seed = 1;
  std::vector<int> ids{1, 2, 3, 4, 5, 6, 7, 8, 9};
  std::string link;
  EmulatorFaults faults;
};

// A symlink at a fixed path (so a rig file can name it), removed on exit if still ours.
class FixedLink {
 public:
  FixedLink(const std::filesystem::path& link, const std::filesystem::path& target) : link_(link) {
    if (link_.empty()) return;
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::symlink_status(link_, ec)) && !std::filesystem::is_symlink(link_, ec)) {
      throw std::runtime_error("--link " + link_.string() + ": exists and is not a symbolic link; not replacing it");
    }
    std::filesystem::remove(link_, ec);
    std::filesystem::create_symlink(target, link_);
    target_ = target;
  }
  ~FixedLink() {
    std::error_code ec;
    if (!link_.empty() && std::filesystem::read_symlink(link_, ec) == target_) std::filesystem::remove(link_, ec);
  }

 private:
  std::filesystem::path link_, target_;
};

int run_emulate(const EmulateOptions& o) {
  // Block the stop signals before any thread starts, then wait for one: the emulator
  // is torn down by its destructor, pseudo-terminal and link folder included.
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);

  std::unique_ptr<SerialEmulator> emu;
  EmulatorOptions eo{o.baud, o.seed, o.faults};
  if (o.device == "ptu") {
    if (eo.baud == 0) eo.baud = 9600;
    emu = make_ptu_emulator(PtuConfig{}, eo);
  } else {
    if (eo.baud == 0) eo.baud = 1000000;
    std::vector<DynamixelServoConfig> servos;
    for (int id : o.ids) {
      if (id < 0 || id > 252) throw std::invalid_argument("--ids: " + std::to_string(id) + " is not a servo ID (0..252)");
      DynamixelServoConfig c;
      c.id = static_cast<std::uint8_t>(id);
      servos.push_back(c);
    }
    emu = make_dynamixel_emulator(servos, eo);
  }
  FixedLink link(o.link, emu->device_path());
  std::cout << (o.link.empty() ? emu->device_path().string() : o.link) << std::endl;
  std::cerr << "eyehand: emulated " << o.device << " at " << eo.baud << " baud on " << emu->pty_path()
            << "; Ctrl-C to stop" << std::endl;
  int sig = 0;
  sigwait(&stop, &sig);
  return 0;
}

}  // namespace

EYEHAND_REGISTER_COMMAND(
    "emulate", "Serve an emulated PTU or Dynamixel chain on a pseudo-terminal (prints its path)",
    [](CLI::App& app) -> std::function<int()> {
      auto o = std::make_shared<EmulateOptions>();
      app.add_option("device", o->device, "ptu or dynamixel")->required()->check(CLI::IsMember({"ptu", "dynamixel"}));
      app.add_option("--baud", o->baud, "Baud rate the emulator's wire time follows (default 9600 PTU, 1000000 Dynamixel)")
          ->check(eyehand::cli::integer_in(50, 4'000'000));
      app.add_option("--seed", o->seed, "Seed of the fault draws")->check(eyehand::cli::seed_value());
      app.add_option("--ids", o->ids, "Dynamixel servo IDs on the chain")->delimiter(',');
      app.add_option("--link", o->link, "Also make this path a symbolic link to the device (e.g. /tmp/eyehand_ptu)");
      app.add_option("--drop", o->faults.drop_probability, "Probability that a reply byte is lost")->check(CLI::Range(0.0, 1.0));
      app.add_option("--garble", o->faults.garble_probability, "Probability that a reply byte is corrupted")->check(CLI::Range(0.0, 1.0));
      app.add_option("--late", o->faults.late_reply_s, "Extra delay before every reply, s")->check(eyehand::cli::number_in(0, 60, "s"));
      app.add_flag("--no-reply", o->faults.no_reply, "Read commands and never answer");
      app.add_option("--alert-period", o->faults.alert_period_s, "Send an unsolicited alert this often, s")->check(eyehand::cli::number_in(0, 3600, "s"));
      return [o] { return run_emulate(*o); };
    });

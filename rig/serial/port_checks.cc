#include "rig/serial/port_checks.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <grp.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

namespace eyehand::rig::serial {

namespace fs = std::filesystem;

bool PortReport::has_warnings() const {
  for (const auto& f : findings)
    if (f.level == PortFinding::Level::kWarning) return true;
  return false;
}

namespace {
std::string mode_text(mode_t m) {
  std::string s = "---------";
  const mode_t bits[9] = {S_IRUSR, S_IWUSR, S_IXUSR, S_IRGRP, S_IWGRP, S_IXGRP, S_IROTH, S_IWOTH, S_IXOTH};
  for (int i = 0; i < 9; ++i)
    if (m & bits[i]) s[i] = "rwx"[i % 3];
  return s;
}
std::string group_name(gid_t g) {
  if (const group* gr = ::getgrgid(g)) return gr->gr_name;
  return std::to_string(g);
}
std::string user_name(uid_t u) {
  if (const passwd* pw = ::getpwuid(u)) return pw->pw_name;
  return std::to_string(u);
}
}  // namespace

PortReport check_port(const std::string& path, const fs::path& sysfs_root) {
  PortReport r;
  r.path = path;
  auto warn = [&](const std::string& m) { r.findings.push_back({PortFinding::Level::kWarning, "port '" + path + "': " + m}); };
  auto info = [&](const std::string& m) { r.findings.push_back({PortFinding::Level::kInfo, "port '" + path + "': " + m}); };
  std::error_code ec;
  r.device = fs::canonical(path, ec);
  if (ec) {
    warn("does not exist (" + ec.message() + "); is the adapter plugged in? ls /dev/serial/by-id/ lists the serial devices, and "
         "those names survive replugging");
    return r;
  }
  struct stat st {};
  if (::stat(r.device.c_str(), &st) != 0 || !S_ISCHR(st.st_mode)) {
    warn(r.device.string() + " is not a character device (a serial port is)");
    return r;
  }
  const std::string owner = "owner " + user_name(st.st_uid) + ", group " + group_name(st.st_gid) + ", mode " + mode_text(st.st_mode);
  if (::access(r.device.c_str(), R_OK | W_OK) != 0) {
    warn(r.device.string() + " (" + owner + "): no read and write permission for this user: add yourself to its group (sudo usermod "
         "-aG " + group_name(st.st_gid) + " $USER, then log out and in again)");
  } else {
    info(r.device.string() + " (" + owner + ")" +
         (::geteuid() == 0 ? "; running as root: a lab user needs the group " + group_name(st.st_gid) : std::string()));
  }
  // USB serial adapters (FTDI: the U2D2, most RS-232 cables) hold short replies for their
  // latency timer before sending them up the USB.
  const std::string name = r.device.filename().string();
  const fs::path timer = sysfs_root / "bus" / "usb-serial" / "devices" / name / "latency_timer";
  std::ifstream in(timer);
  int ms = 0;
  if (in >> ms) {
    r.latency_timer_ms = ms;
    if (ms > 1) {
      warn("the USB adapter's latency timer is " + std::to_string(ms) + " ms (" + timer.string() +
           "): every reply waits up to that long; set it to 1: echo 1 | sudo tee " + timer.string() +
           ", and for good the udev rule in docs/hardware.md, \"Bringing up real hardware\"");
    } else {
      info("latency timer " + std::to_string(ms) + " ms");
    }
  } else {
    info("no latency timer under " + (sysfs_root / "bus" / "usb-serial" / "devices" / name).string() + " (not a USB serial adapter)");
  }
  return r;
}

}  // namespace eyehand::rig::serial

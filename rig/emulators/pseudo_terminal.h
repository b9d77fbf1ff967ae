// A pseudo-terminal pair (openpty): the emulated device holds the master side, a
// backend opens the slave side by path as it would /dev/ttyUSB0. Closing the master
// is an unplugged cable: the slave side then reads EOF and writes fail with EIO.
#pragma once

#include <string>

namespace eyehand::rig::emulators {

class PseudoTerminal {
 public:
  // Throws std::runtime_error with the system's reason.
  PseudoTerminal();
  ~PseudoTerminal();
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  int master() const { return master_; }
  const std::string& slave_path() const { return slave_path_; }  // /dev/pts/N

 private:
  int master_ = -1;
  // Kept open so the master does not see a hang-up while no backend has the port open.
  int slave_ = -1;
  std::string slave_path_;
};

}  // namespace eyehand::rig::emulators

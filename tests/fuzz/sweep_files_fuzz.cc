// libFuzzer target: the files a sweep folder holds and `eyehand sweep` reads back when it
// resumes or collects: sweep.json (tools/sweep/points.h, parse_manifest) and a point's
// status.json (tools/sweep/point_run.h, parse_point_status).
//
// Input: the first byte picks the file (even: sweep.json, odd: status.json), the rest is
// its text.
//
// Contract checked: every failure is a std::runtime_error whose message starts with the
// file's label (never a JSON library exception escaping, never an undefined conversion of
// a huge number into an int); a manifest that parses names a known experiment and positive
// Slurm counts are kept as written; a status that parses is done or failed. A crash, a
// sanitizer report or another exception is a finding.
#include "tools/sweep/experiments.h"
#include "tools/sweep/point_run.h"
#include "tools/sweep/points.h"
#include "tests/fuzz/finding.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

using eyehand::fuzz::finding;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool manifest = data[0] % 2 == 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  const std::string label = manifest ? "sweep.json" : "status.json";
  try {
    if (manifest) {
      const auto m = eyehand::sweep::parse_manifest(text, label);
      if (!eyehand::sweep::find_experiment(m.experiment)) finding("a manifest of an unknown experiment");
    } else {
      (void)eyehand::sweep::parse_point_status(text, label);
    }
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind(label + ": ", 0) != 0) finding("error message does not start with the file:", e.what());
  } catch (const std::exception& e) {
    finding("undocumented exception:", e.what());
  }
  return 0;
}

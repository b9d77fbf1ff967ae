// libFuzzer target: a stamps file beside a video stream (rig/backends/camera/frame_stamps.h),
// "<index> <ns>" per line, read by FrameStampReader for frames 0, 1, 2, ... as the camera
// backend asks for them, and each line by parse_stamp_line.
//
// Input: the file's bytes (written to a file of this process's own; the reader polls a
// regular file).
//
// Contract checked: stamp_of returns true only with a stamp in (0, kMaxStampNs] that is
// later than the one before, false with a reason naming the file otherwise; a line
// parse_stamp_line accepts is at most kMaxStampLineBytes long and its stamp in range; a
// reason echoes at most 80 characters of the line. A crash, a sanitizer report, an
// exception or a hang (every read is at the file's end at once) is a finding.
#include "rig/backends/camera/frame_stamps.h"
#include "tests/fuzz/finding.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>

namespace {

using eyehand::fuzz::finding;
namespace fs = std::filesystem;
namespace camera = eyehand::rig::camera;

const fs::path& stamps_file() {
  static const fs::path file = [] {
    std::string templ = (fs::temp_directory_path() / "eyehand_fuzz_stamps_XXXXXX").string();
    if (!mkdtemp(templ.data())) std::abort();
    return fs::path(templ) / "frames.stamps";
  }();
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  for (std::size_t at = 0; at <= input.size();) {
    std::size_t end = input.find('\n', at);
    if (end == std::string_view::npos) end = input.size();
    const std::string line(input.substr(at, end - at));
    std::uint64_t index = 0;
    std::int64_t ns = 0;
    const std::string problem = camera::parse_stamp_line(line, index, ns);
    if (problem.empty() && (line.size() > camera::kMaxStampLineBytes || ns <= 0 || ns > camera::kMaxStampNs))
      finding("a stamp line accepted out of range", line.substr(0, 80));
    if (problem.size() > 400) finding("a reason that echoes the line whole");
    at = end + 1;
  }
  { std::ofstream(stamps_file(), std::ios::binary | std::ios::trunc).write(input.data(), static_cast<std::streamsize>(size)); }
  try {
    camera::FrameStampReader reader(stamps_file());
    std::int64_t previous = 0;
    for (std::uint64_t frame = 0; frame < 64; ++frame) {
      std::int64_t ns = 0;
      std::string why;
      if (!reader.stamp_of(frame, 0.0, ns, why)) {
        if (why.rfind(stamps_file().string(), 0) != 0) finding("a reason that does not name the file:", why);
        if (why.size() > 600) finding("a reason that echoes the line whole");
        break;
      }
      if (ns <= previous || ns > camera::kMaxStampNs) finding("a stamp out of range or not increasing");
      previous = ns;
    }
  } catch (const std::exception& e) {
    finding("exception:", e.what());
  }
  return 0;
}

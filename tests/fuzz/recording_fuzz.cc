// libFuzzer target: a recording's manifest (JSON) and its frame and joint CSV files, read by
// the parsers RecordingReader runs (rig/recording.h) on the files' text.
//
// Input: the manifest, then each CSV after a line "~~~~": frames.csv, then joints_<group>.csv
// for each group. The manifest is parsed; the first CSV as frame rows; each further one as the
// joint rows of the manifest's group in that place (its joint count), or, when the manifest has
// no such group, of a group of (place - 2) joints, so the CSV parser is reached whatever the
// manifest.
//
// Contract checked: every failure is a std::runtime_error whose message starts with the file's
// label; a layout that parses has unique group names that can name files, joints of a known
// kind with lower <= upper, a camera spec that validates; rows that parse have strictly
// increasing ticks, finite values, one of each per joint. Anything else - a crash, a sanitizer
// report, another exception - is a finding.
#include "rig/recording.h"
#include "tests/fuzz/finding.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

using eyehand::fuzz::finding;

using namespace eyehand::rig;

constexpr std::string_view kSeparator = "\n~~~~\n";

template <typename F>
void expect_clean(const std::string& label, F&& parse) {
  try {
    parse();
  } catch (const std::runtime_error& e) {
    const std::string_view what(e.what());
    if (what.find(label) == std::string_view::npos) finding("error message does not name the file:", e.what());
  } catch (const std::exception& e) {
    finding("undocumented exception:", e.what());
  }
}

void check_layout(const RecordingLayout& layout) {
  for (std::size_t i = 0; i < layout.groups.size(); ++i) {
    const auto& [name, spec] = layout.groups[i];
    if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..") finding("a group name that cannot name a file", name);
    for (std::size_t k = 0; k < i; ++k) {
      if (layout.groups[k].first == name) finding("a group named twice", name);
    }
    for (const auto& j : spec.joints) {
      if (!(j.lower <= j.upper)) finding("a joint with lower > upper", j.name);
    }
  }
  if (layout.stereo) {
    try {
      layout.stereo->validate();
    } catch (const std::invalid_argument& e) {
      finding("a camera spec that does not validate", e.what());
    }
  }
  if (!(layout.tick_seconds > 0) || !std::isfinite(layout.tick_seconds)) finding("a tick that is not positive and finite");
}

template <typename Row>
void check_rows(const std::vector<Row>& rows) {
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].tick <= rows[i - 1].tick) finding("ticks that do not increase");
  }
}

void check_joint_rows(const std::vector<RecordedGroupSample>& rows, std::size_t joints) {
  check_rows(rows);
  for (const auto& r : rows) {
    for (const auto* v : {&r.state.position, &r.state.velocity, &r.state.effort}) {
      if (v->size() != joints) finding("a joint row with another count of values than joints");
      for (double x : *v) {
        if (!std::isfinite(x)) finding("a non-finite joint value");
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  for (std::size_t at = 0;;) {
    const std::size_t end = input.find(kSeparator, at);
    parts.emplace_back(input.substr(at, end == std::string_view::npos ? std::string_view::npos : end - at));
    if (end == std::string_view::npos) break;
    at = end + kSeparator.size();
  }

  RecordingLayout layout;
  bool have_layout = false;
  expect_clean("manifest.json", [&] {
    layout = parse_recording_manifest(parts[0], "manifest.json");
    have_layout = true;
    check_layout(layout);
  });
  if (parts.size() > 1) {
    expect_clean("frames.csv", [&] { check_rows(parse_frame_rows(parts[1], "frames.csv")); });
  }
  for (std::size_t p = 2; p < parts.size(); ++p) {
    const std::size_t g = p - 2;
    const bool known = have_layout && g < layout.groups.size();
    const std::size_t joints = known ? layout.groups[g].second.size() : g;
    const std::string label = known ? "joints_" + layout.groups[g].first + ".csv" : "joints.csv";
    expect_clean(label, [&] { check_joint_rows(parse_joint_rows(parts[p], label, joints), joints); });
  }
  return 0;
}

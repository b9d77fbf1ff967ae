// libFuzzer target: the completion manifest of an output folder that a later command reads
// (tools/protocols/completion.h, parse_completion_manifest): eyehand train's networks.
//
// Input: the manifest's text.
//
// Contract checked: every failure is a std::runtime_error whose message starts with the
// label (never a JSON library exception); every file a manifest that parses lists is a
// relative path that stays inside the folder. A crash, a sanitizer report or another
// exception is a finding.
#include "tools/protocols/completion.h"
#include "tests/fuzz/finding.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

using eyehand::fuzz::finding;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    for (const auto& f : eyehand::protocols::parse_completion_manifest(text, "manifest.json")) {
      const auto normal = f.path.lexically_normal();
      if (f.path.empty() || f.path.is_absolute() || *normal.begin() == "..") finding("a path outside the folder", f.path.string());
    }
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind("manifest.json: ", 0) != 0) finding("error message does not start with the file:", e.what());
  } catch (const std::exception& e) {
    finding("undocumented exception:", e.what());
  }
  return 0;
}

// The one way a file of outside input is read: regular files only, each kind of file
// with a size limit, and the nesting depth of YAML, JSON and XML measured before a
// recursive parser sees the text. Without it a FIFO given as a rig hangs in open(),
// /dev/zero fills memory until bad_alloc names nothing, and a calibration nested
// 100,000 levels deep overflows the stack inside OpenCV's FileStorage parser.
// Header and library of the lowest floor (model), so that rig, the backends and the
// protocols read through the same checks.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <filesystem>
#include <string>
#include <string_view>

namespace eyehand::model {

// A file refused by the checks below: what() is "FILE: problem".
class InputError : public std::runtime_error {
 public:
  InputError(const std::filesystem::path& file, const std::string& problem)
      : std::runtime_error(file.string() + ": " + problem), file_(file), problem_(problem) {}
  const std::filesystem::path& file() const { return file_; }
  const std::string& problem() const { return problem_; }

 private:
  std::filesystem::path file_;
  std::string problem_;
};

// What a file is read as; each kind has its own size limit (max_input_bytes).
enum class InputKind {
  kRigDescription,  // rig YAML, sweep plans: 1 MiB
  kUrdf,            // 64 MiB
  kMesh,            // STL, OBJ, DAE: 512 MiB
  kCsv,             // recordings' and data sets' tables: 256 MiB
  kCalibration,     // OpenCV FileStorage or ROS camera_info: 1 MiB
  kManifest,        // JSON manifests and status files: 16 MiB
  kImage,           // PNG frames of a recording: 256 MiB
};

// The limit of `kind`, bytes.
std::uintmax_t max_input_bytes(InputKind kind);
// "rig description", "URDF", ...: how messages name the kind.
const char* input_kind_name(InputKind kind);

// Checks that `file` is a regular file (a FIFO, device, socket or folder is refused by
// name) no larger than the kind's limit, without blocking: a FIFO is opened
// non-blocking and refused. Throws InputError.
void check_input_file(const std::filesystem::path& file, InputKind kind);
// The same checks, then the file's bytes; the read stops at the limit even when the
// file grows meanwhile. Throws InputError.
std::string read_input_file(const std::filesystem::path& file, InputKind kind);

// The deepest nesting of `text` read as YAML (or JSON, which is YAML): flow brackets
// open outside quotes and comments, plus the block structure (indentation and the "- ",
// "? " and ": " that open a nested block on one line). Over-counts rather than
// under-counts, so a limit of some hundreds still admits every real file.
int yaml_nesting_depth(std::string_view text);
// The deepest element nesting of `text` read as XML (comments, CDATA, declarations and
// quoted attribute values skipped).
int xml_nesting_depth(std::string_view text);
// Throws std::runtime_error "LABEL: nested N levels deep, above the limit of MAX ..."
// when `text` (XML when its first non-blank character is '<', YAML otherwise) nests
// deeper than `max_depth`.
void check_nesting_depth(std::string_view text, const std::string& label, int max_depth);

// `text` cut to `max_chars` characters (with "..." and the full length after a cut) and
// its control and non-ASCII bytes escaped (\n, \x1b): how a message echoes a value it
// refuses, so a 50 MB cell or binary bytes never reach a terminal whole.
std::string quote_for_message(std::string_view text, std::size_t max_chars = 80);

}  // namespace eyehand::model

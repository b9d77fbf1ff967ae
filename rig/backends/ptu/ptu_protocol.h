// The ASCII protocol of FLIR / Directed Perception PTU-D46 and E46 pan-tilt units.
//
// Host to unit: commands of letters and an optional signed number, each ended by a
// space or CR ("PP1200 ", "TP ", "FT "). A query is the command without a number.
// Unit to host, one line per command, ended by CR LF:
//   "*"                   success (terse feedback, FT)
//   "* 1200"              a query's answer (terse); verbose (FV) adds words:
//                         "* Current Pan position is 1200"
//   "! Illegal command"   failure, with its message
// and, unasked: "!P" / "!T" when an axis hits a limit, and after a power-up a banner
// of text lines ("... Initializing..."), after which feedback is verbose and echo
// is on again (the unit echoes every character it receives until "ED").
// Positions are counts; PR / TR give the resolution in arc-seconds per count.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace eyehand::rig::ptu {

enum class Axis : char { kPan = 'P', kTilt = 'T' };

// "PP1200 ", "TP ", "PS1000 ": the command text with its terminating space.
std::string command(std::string_view name, std::optional<long> value = std::nullopt);
std::string position_query(Axis axis);                // "PP " / "TP "
std::string position_command(Axis axis, long counts); // "PP<n> " / "TP<n> "

// Arc-seconds per count to radians per count.
double arcsec_to_rad(double arcsec);

struct Reply {
  enum class Kind {
    kOk,      // "*" with an optional value text
    kError,   // "! message"
    kAlert,   // "!P" or "!T": an axis hit a limit
    kBanner,  // a line that is neither: power-up text
  };
  Kind kind = Kind::kOk;
  std::string text;  // the value (kOk), the message (kError), the axis letter (kAlert), the line (kBanner)
  std::string echo;  // characters before the reply on its line: the unit echoing the command
};
const char* reply_kind_name(Reply::Kind kind);

// The number in a query's answer, terse ("1200") or verbose ("Current Pan position is
// 1200", "185.1428 seconds arc per Pan position"): its first word that is a number.
// nullopt when there is none or it is not finite.
std::optional<double> reply_number(const Reply& reply);
// The same number as a count (positions, limits, speeds): nullopt unless it is a whole
// number within +-kMaxCount, so that a garbled "* 1e300" never reaches an integer cast.
inline constexpr long kMaxCount = 2147483647;
std::optional<long> reply_count(const Reply& reply);

// One tick of the backend's traffic with the unit (a goal for both axes and a position
// query, with their replies), s, at `baud`, plus `usb_latency_s` for each of its two
// waits for a reply (a USB adapter's latency timer).
double tick_wire_seconds(unsigned baud, double usb_latency_s);

// Splits the unit's byte stream into replies. Alerts are taken out wherever they
// appear (also glued to the front of a reply: "!P*").
class ReplyReader {
 public:
  void feed(std::string_view bytes) { buffer_.append(bytes); }
  // The next complete reply, or nullopt until a line end arrives. Empty lines are skipped.
  std::optional<Reply> next();
  void clear() { buffer_.clear(); }
  std::size_t buffered() const { return buffer_.size(); }

 private:
  std::string buffer_;
};

// One command as the unit reads it (used by the emulator): name in upper case and
// the number if any. Returns nullopt for a malformed token (letters missing, a
// number that does not parse).
struct ParsedCommand {
  std::string name;
  std::optional<long> value;
};
std::optional<ParsedCommand> parse_command(std::string_view token);

}  // namespace eyehand::rig::ptu

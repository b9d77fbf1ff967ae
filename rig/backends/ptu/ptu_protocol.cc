#include "rig/backends/ptu/ptu_protocol.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>

namespace eyehand::rig::ptu {

std::string command(std::string_view name, std::optional<long> value) {
  std::string s(name);
  if (value) s += std::to_string(*value);
  return s + ' ';
}

std::string position_query(Axis axis) { return command(std::string(1, static_cast<char>(axis)) + "P"); }
std::string position_command(Axis axis, long counts) {
  return command(std::string(1, static_cast<char>(axis)) + "P", counts);
}

double arcsec_to_rad(double arcsec) { return arcsec / 3600.0 * std::numbers::pi / 180.0; }

const char* reply_kind_name(Reply::Kind kind) {
  switch (kind) {
    case Reply::Kind::kOk: return "ok";
    case Reply::Kind::kError: return "error";
    case Reply::Kind::kAlert: return "alert";
    case Reply::Kind::kBanner: return "banner";
  }
  return "unknown";
}

std::optional<double> reply_number(const Reply& reply) {
  if (reply.kind != Reply::Kind::kOk) return std::nullopt;
  // The first word that is a number: last in "Current Pan position is 1200", first in
  // "185.1428 seconds arc per Pan position", alone in terse feedback.
  const std::string& t = reply.text;
  std::size_t at = 0;
  while (at < t.size()) {
    const std::size_t begin = t.find_first_not_of(" \t", at);
    if (begin == std::string::npos) break;
    std::size_t end = t.find_first_of(" \t", begin);
    if (end == std::string::npos) end = t.size();
    double v = 0;
    const char* first = t.data() + begin;
    if (*first == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, t.data() + end, v);
    if (ec == std::errc() && ptr == t.data() + end) return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
    at = end;
  }
  return std::nullopt;
}

double tick_wire_seconds(unsigned baud, double usb_latency_s) {
  // "PP-1234 TP-567 " and its "*\r\n*\r\n", then "PP TP " and "* -1234\r\n* -567\r\n":
  // a goal and a measurement of both axes, with five-digit counts.
  const double bytes = 15 + 6 + 6 + 18;
  return bytes * 10.0 / baud + 2 * usb_latency_s;
}

std::optional<long> reply_count(const Reply& reply) {
  const std::optional<double> v = reply_number(reply);
  if (!v || std::abs(*v) > static_cast<double>(kMaxCount) || *v != std::floor(*v)) return std::nullopt;
  return static_cast<long>(*v);
}

std::optional<Reply> ReplyReader::next() {
  for (;;) {
    // Alerts first, wherever they start a line or stand before a reply.
    std::size_t lead = buffer_.find_first_not_of("\r\n");
    if (lead == std::string::npos) {
      buffer_.clear();
      return std::nullopt;
    }
    buffer_.erase(0, lead);
    if (buffer_.size() >= 2 && buffer_[0] == '!' && (buffer_[1] == 'P' || buffer_[1] == 'T')) {
      Reply r{Reply::Kind::kAlert, std::string(1, buffer_[1]), ""};
      buffer_.erase(0, 2);
      return r;
    }
    const std::size_t eol = buffer_.find_first_of("\r\n");
    if (eol == std::string::npos) return std::nullopt;
    std::string line = buffer_.substr(0, eol);
    buffer_.erase(0, eol + 1);
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    Reply r;
    const std::size_t mark = line.find_first_of("*!");
    if (mark == std::string::npos) {
      r.kind = Reply::Kind::kBanner;
      r.text = line;
      return r;
    }
    r.echo = line.substr(0, mark);
    std::string rest = line.substr(mark + 1);
    const std::size_t b = rest.find_first_not_of(" \t");
    rest = b == std::string::npos ? "" : rest.substr(b);
    while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t')) rest.pop_back();
    if (line[mark] == '*') {
      r.kind = Reply::Kind::kOk;
    } else if (!rest.empty() && (rest[0] == 'P' || rest[0] == 'T') && (rest.size() == 1 || line[mark + 1] != ' ')) {
      r.kind = Reply::Kind::kAlert;  // "!P" after an echo
      rest = rest.substr(0, 1);
    } else {
      r.kind = Reply::Kind::kError;
    }
    r.text = rest;
    return r;
  }
}

std::optional<ParsedCommand> parse_command(std::string_view token) {
  ParsedCommand c;
  std::size_t i = 0;
  while (i < token.size() && std::isalpha(static_cast<unsigned char>(token[i]))) {
    c.name += static_cast<char>(std::toupper(static_cast<unsigned char>(token[i])));
    ++i;
  }
  if (c.name.empty()) return std::nullopt;
  if (i == token.size()) return c;
  long v = 0;
  const char* first = token.data() + i;
  if (*first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, token.data() + token.size(), v);
  if (ec != std::errc() || ptr != token.data() + token.size()) return std::nullopt;
  c.value = v;
  return c;
}

}  // namespace eyehand::rig::ptu

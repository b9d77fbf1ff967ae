// libFuzzer target: the PTU reply parser (rig/backends/ptu/ptu_protocol.h) on arbitrary bytes
// from the unit, fed in pieces as the session's reads deliver them.
//
// The input's first byte chooses where the stream is cut (reads of 1 to 16 bytes, in a pattern
// drawn from that byte); the rest is the stream. Contract checked: replies come out the same
// however the stream is cut (the reader keeps partial lines until their end arrives), each
// reply is one of the four kinds, the number read from a reply is finite and a count is a whole
// number within +-kMaxCount; the reader holds no more than the bytes not yet given out. A
// crash, a sanitizer report or a broken contract is a finding.
#include "rig/backends/ptu/ptu_protocol.h"
#include "tests/fuzz/finding.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace {

using eyehand::fuzz::finding;

using eyehand::rig::ptu::Reply;
using eyehand::rig::ptu::ReplyReader;

bool same(const Reply& a, const Reply& b) { return a.kind == b.kind && a.text == b.text && a.echo == b.echo; }

void check(const Reply& r) {
  switch (r.kind) {
    case Reply::Kind::kOk:
    case Reply::Kind::kError:
    case Reply::Kind::kBanner: break;
    case Reply::Kind::kAlert:
      if (r.text != "P" && r.text != "T") finding("an alert names an axis other than P or T");
      break;
    default: finding("a reply of no known kind");
  }
  if (const auto v = eyehand::rig::ptu::reply_number(r); v && !std::isfinite(*v)) finding("reply_number gave a non-finite number");
  if (const auto c = eyehand::rig::ptu::reply_count(r)) {
    if (*c > eyehand::rig::ptu::kMaxCount || *c < -eyehand::rig::ptu::kMaxCount) finding("reply_count out of range");
    if (eyehand::rig::ptu::reply_number(r) != static_cast<double>(*c)) finding("reply_count differs from reply_number");
  }
}

std::vector<Reply> drain(ReplyReader& reader) {
  std::vector<Reply> out;
  while (auto r = reader.next()) {
    check(*r);
    out.push_back(*r);
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const unsigned pattern = data[0];
  const std::string_view stream(reinterpret_cast<const char*>(data + 1), size - 1);

  ReplyReader whole;
  whole.feed(stream);
  const std::vector<Reply> expected = drain(whole);
  if (whole.buffered() > stream.size()) finding("the reader holds more bytes than it was given");

  ReplyReader pieces;
  std::vector<Reply> got;
  std::size_t at = 0;
  for (unsigned k = 0; at < stream.size(); ++k) {
    const std::size_t n = 1 + ((pattern >> (k % 8)) ^ (k * 7)) % 16;
    pieces.feed(stream.substr(at, n));
    at += std::min(n, stream.size() - at);
    for (Reply& r : drain(pieces)) got.push_back(std::move(r));
  }
  if (got.size() != expected.size()) finding("a different number of replies when the stream is cut into pieces");
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (!same(got[i], expected[i])) finding("a different reply when the stream is cut into pieces");
  }
  if (pieces.buffered() != whole.buffered()) finding("a different remainder when the stream is cut into pieces");
  return 0;
}

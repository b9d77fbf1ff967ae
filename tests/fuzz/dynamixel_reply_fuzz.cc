// libFuzzer target: the Dynamixel Protocol 2.0 packet reader (rig/backends/dynamixel/
// dynamixel_protocol.h) on arbitrary bytes from the bus, fed in pieces as the bus's reads
// deliver them, each packet then read as the bus reads a status packet.
//
// The input's first byte chooses where the stream is cut (reads of 1 to 32 bytes); the rest
// is the stream. Contract checked: every packet taken out encodes back to exactly the bytes
// it came from (header, stuffing, length and CRC all checked), its CRC is right; the bytes
// given out as packets, dropped as garbage and still buffered add up to the bytes fed; the
// packets are the same however the stream is cut. A crash, a sanitizer report or a broken
// contract is a finding.
#include "rig/backends/dynamixel/dynamixel_protocol.h"
#include "tests/fuzz/finding.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace {

using eyehand::fuzz::finding;

namespace dxl = eyehand::rig::dynamixel;

struct Taken {
  std::vector<dxl::Packet> packets;
  std::size_t packet_bytes = 0;
};

// Takes every packet out of the reader, as Bus::once does, and reads each as a status packet.
void drain(dxl::PacketReader& reader, Taken& out) {
  for (;;) {
    dxl::Packet p;
    std::string why;
    const dxl::ParseResult r = reader.next(p, &why);
    if (r == dxl::ParseResult::kNeedMore) return;
    if (r != dxl::ParseResult::kPacket) {
      if (why.empty()) finding("a rejected packet without a reason");
      continue;
    }
    const dxl::Bytes bytes = dxl::encode(p);
    if (bytes.size() < 10) finding("a packet shorter than header, id, length, instruction and CRC");
    if (dxl::crc16(std::span(bytes).first(bytes.size() - 2)) != dxl::get_u16(bytes, bytes.size() - 2)) {
      finding("a packet whose encoding has a wrong CRC");
    }
    out.packet_bytes += bytes.size();
    if (p.instruction == dxl::kStatus && !p.params.empty()) {
      (void)dxl::status_error_name(p.params[0]);  // the bus's check of the error byte
      if (p.params.size() >= 5) (void)dxl::get_u32(p.params, 1);
    }
    out.packets.push_back(std::move(p));
  }
}

bool same(const dxl::Packet& a, const dxl::Packet& b) {
  return a.id == b.id && a.instruction == b.instruction && a.params == b.params;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const unsigned pattern = data[0];
  const std::span<const std::uint8_t> stream(data + 1, size - 1);

  dxl::PacketReader whole;
  whole.feed(stream);
  Taken expected;
  drain(whole, expected);
  if (expected.packet_bytes + whole.discarded() + whole.buffered() != stream.size()) {
    finding("packets, discarded and buffered bytes do not add up to the bytes fed");
  }
  // Each packet re-encodes to the bytes it was read from: find them in order in the stream.
  std::size_t from = 0;
  for (const auto& p : expected.packets) {
    const dxl::Bytes bytes = dxl::encode(p);
    const auto at = std::search(stream.begin() + static_cast<std::ptrdiff_t>(from), stream.end(), bytes.begin(), bytes.end());
    if (at == stream.end()) finding("a packet that does not re-encode to bytes of the stream");
    from = static_cast<std::size_t>(at - stream.begin()) + bytes.size();
  }

  dxl::PacketReader pieces;
  Taken got;
  std::size_t at = 0;
  for (unsigned k = 0; at < stream.size(); ++k) {
    const std::size_t n = std::min<std::size_t>(1 + ((pattern >> (k % 8)) ^ (k * 13)) % 32, stream.size() - at);
    pieces.feed(stream.subspan(at, n));
    at += n;
    drain(pieces, got);
  }
  if (got.packets.size() != expected.packets.size()) finding("a different number of packets when the stream is cut into pieces");
  for (std::size_t i = 0; i < got.packets.size(); ++i) {
    if (!same(got.packets[i], expected.packets[i])) finding("a different packet when the stream is cut into pieces");
  }
  return 0;
}

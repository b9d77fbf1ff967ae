// Protocol 2.0 packets against the bytes the protocol's documentation gives, and
// every malformed case a bus produces.
#include "rig/backends/dynamixel/dynamixel_protocol.h"

#include <gtest/gtest.h>

namespace eyehand::rig::dynamixel {
namespace {

Bytes from_text(const std::string& s) { return Bytes(s.begin(), s.end()); }

TEST(DynamixelCrc, CheckValueOfTheCrc16Parameters) {
  // CRC-16/BUYPASS (poly 0x8005, init 0, not reflected): check value 0xFEE8.
  EXPECT_EQ(crc16(from_text("123456789")), 0xFEE8);
  EXPECT_EQ(crc16(Bytes{}), 0x0000);
}

TEST(DynamixelPacket, PingToIdOneIsTheDocumentedBytes) {
  EXPECT_EQ(encode(ping(1)), (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x03, 0x00, 0x01, 0x19, 0x4E}));
}

TEST(DynamixelPacket, SyncWriteOfTwoGoalsIsTheDocumentedBytes) {
  // The e-manual's example: goal position 150 to ID 1 and 170 to ID 2.
  Bytes data;
  put_u32(data, 150);
  put_u32(data, 170);
  const std::uint8_t ids[] = {1, 2};
  EXPECT_EQ(encode(sync_write(kGoalPosition, 4, ids, data)),
            (Bytes{0xFF, 0xFF, 0xFD, 0x00, 0xFE, 0x11, 0x00, 0x83, 0x74, 0x00, 0x04, 0x00, 0x01, 0x96, 0x00, 0x00, 0x00,
                   0x02, 0xAA, 0x00, 0x00, 0x00, 0x82, 0x87}));
}

TEST(DynamixelPacket, ParsesBackWhatItEncodes) {
  const std::uint8_t ids[] = {1, 2, 3};
  const Packet p = sync_read(kPresentPosition, 4, ids);
  PacketReader r;
  r.feed(encode(p));
  Packet q;
  ASSERT_EQ(r.next(q), ParseResult::kPacket);
  EXPECT_EQ(q.id, kBroadcastId);
  EXPECT_EQ(q.instruction, kSyncRead);
  EXPECT_EQ(q.params, p.params);
  EXPECT_EQ(get_u16(q.params, 0), kPresentPosition);
  EXPECT_EQ(r.buffered(), 0u);
}

TEST(DynamixelPacket, StuffsAHeaderInThePayloadAndCountsTheStuffedByte) {
  const Bytes data{0xFF, 0xFF, 0xFD, 0x01};
  const Bytes b = encode(write(3, kGoalPosition, data));
  // params: 74 00 FF FF FD [FD] 01 -> LEN = 1 (inst) + 7 + 2 (crc) = 10
  EXPECT_EQ(get_u16(b, 5), 10);
  const Bytes payload(b.begin() + 8, b.end() - 2);
  EXPECT_EQ(payload, (Bytes{0x74, 0x00, 0xFF, 0xFF, 0xFD, 0xFD, 0x01}));
  EXPECT_EQ(get_u16(b, b.size() - 2), crc16(std::span(b).first(b.size() - 2)));
  PacketReader r;
  r.feed(b);
  Packet q;
  ASSERT_EQ(r.next(q), ParseResult::kPacket);
  EXPECT_EQ(Bytes(q.params.begin() + 2, q.params.end()), data);
}

TEST(DynamixelPacket, StuffingAtTheEndOfThePayloadBeforeTheCrc) {
  const Bytes data{0x10, 0xFF, 0xFF, 0xFD};
  const Packet p = status(5, 0, data);
  const Bytes b = encode(p);
  EXPECT_EQ(b[b.size() - 3], 0xFD) << "the stuffing byte sits right before the CRC";
  EXPECT_EQ(b[b.size() - 4], 0xFD);
  PacketReader r;
  r.feed(b);
  Packet q;
  ASSERT_EQ(r.next(q), ParseResult::kPacket);
  EXPECT_EQ(q.params, p.params);
}

TEST(DynamixelPacket, UnstuffedHeaderInAPayloadIsMalformed) {
  // Hand-built: payload FF FF FD 01 without the stuffing byte, valid CRC.
  Bytes b{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x08, 0x00, 0x55, 0x00, 0xFF, 0xFF, 0xFD, 0x01};
  put_u16(b, crc16(b));
  PacketReader r;
  r.feed(b);
  Packet q;
  std::string why;
  EXPECT_EQ(r.next(q, &why), ParseResult::kMalformed);
  EXPECT_NE(why.find("stuffed"), std::string::npos) << why;
}

TEST(DynamixelPacket, ShortPacketWaitsForMoreBytes) {
  const Bytes b = encode(status(1, 0, Bytes{0x01, 0x02}));
  PacketReader r;
  Packet q;
  for (std::size_t n = 0; n + 1 < b.size(); ++n) {
    r.feed(std::span(b).subspan(n, 1));
    EXPECT_EQ(r.next(q), ParseResult::kNeedMore) << "after " << n + 1 << " bytes";
  }
  r.feed(std::span(b).last(1));
  EXPECT_EQ(r.next(q), ParseResult::kPacket);
}

TEST(DynamixelPacket, BadCrcIsReportedAndTheNextPacketStillParses) {
  Bytes bad = encode(status(1, 0, Bytes{0x10, 0x20}));
  bad[bad.size() - 1] ^= 0x01;
  const Bytes good = encode(status(2, 0, Bytes{0x30}));
  PacketReader r;
  r.feed(bad);
  r.feed(good);
  Packet q;
  std::string why;
  EXPECT_EQ(r.next(q, &why), ParseResult::kBadCrc);
  EXPECT_NE(why.find("crc"), std::string::npos);
  ASSERT_EQ(r.next(q), ParseResult::kPacket);
  EXPECT_EQ(q.id, 2);
}

TEST(DynamixelPacket, GarbageBetweenRepliesIsSkippedAndCounted) {
  PacketReader r;
  r.feed(Bytes{0x00, 0x13, 0xFF, 0x42});
  r.feed(encode(status(1, 0, Bytes{0xAA})));
  r.feed(Bytes{0xFF, 0xFF, 0x00, 0x7E});  // a header start that is not one
  r.feed(encode(status(2, 0, Bytes{0xBB})));
  Packet a, b;
  ASSERT_EQ(r.next(a), ParseResult::kPacket);
  ASSERT_EQ(r.next(b), ParseResult::kPacket);
  EXPECT_EQ(a.id, 1);
  EXPECT_EQ(b.id, 2);
  EXPECT_EQ(r.discarded(), 8u);
}

TEST(DynamixelPacket, ImpossibleLengthIsMalformed) {
  PacketReader r;
  r.feed(Bytes{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0xFF, 0xFF, 0x55});
  Packet q;
  std::string why;
  EXPECT_EQ(r.next(q, &why), ParseResult::kMalformed);
  EXPECT_NE(why.find("length"), std::string::npos);
}

TEST(DynamixelPacket, StatusErrorByteCarriesTheHardwareAlertAndTheResult) {
  const Packet p = status(4, kHardwareAlertBit | 0x04, Bytes{});
  PacketReader r;
  r.feed(encode(p));
  Packet q;
  ASSERT_EQ(r.next(q), ParseResult::kPacket);
  ASSERT_FALSE(q.params.empty());
  EXPECT_TRUE(q.params[0] & kHardwareAlertBit);
  EXPECT_STREQ(status_error_name(q.params[0]), "data range error");
}

}  // namespace
}  // namespace eyehand::rig::dynamixel

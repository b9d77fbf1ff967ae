// The PTU's ASCII replies as the unit sends them: terse, verbose, echoed, errors,
// alerts glued to replies, banners, and byte streams cut anywhere.
#include "rig/backends/ptu/ptu_protocol.h"

#include <gtest/gtest.h>

namespace eyehand::rig::ptu {
namespace {

std::vector<Reply> all(const std::string& bytes) {
  ReplyReader r;
  r.feed(bytes);
  std::vector<Reply> out;
  while (auto x = r.next()) out.push_back(*x);
  return out;
}

TEST(PtuCommands, TextAsTheUnitReadsIt) {
  EXPECT_EQ(position_command(Axis::kPan, -1200), "PP-1200 ");
  EXPECT_EQ(position_query(Axis::kTilt), "TP ");
  EXPECT_EQ(command("FT"), "FT ");
  EXPECT_NEAR(arcsec_to_rad(185.1428), 185.1428 / 3600.0 * 3.14159265358979 / 180.0, 1e-15);
}

TEST(PtuReplies, TerseAndVerboseAnswersGiveTheSameNumber) {
  const auto r = all("* 1200\r\n* Current Pan position is -340\r\n*\r\n");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(reply_number(r[0]), 1200.0);
  EXPECT_EQ(reply_number(r[1]), -340.0);
  EXPECT_EQ(r[2].kind, Reply::Kind::kOk);
  EXPECT_FALSE(reply_number(r[2]).has_value());
}

// A count (limits, speeds, positions) is a whole number an integer holds: the unit's garbled
// "* 1e300" used to reach static_cast<long>, which is undefined past long's range.
TEST(PtuReplies, CountsAreWholeNumbersInRange) {
  const auto r = all("* -3090\r\n* 1e300\r\n* 12.5\r\n* 2147483648\r\n* Current Pan position is 604\r\n");
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(reply_count(r[0]), -3090L);
  EXPECT_EQ(reply_number(r[1]), 1e300);
  EXPECT_FALSE(reply_count(r[1]).has_value());
  EXPECT_FALSE(reply_count(r[2]).has_value());
  EXPECT_FALSE(reply_count(r[3]).has_value());
  EXPECT_EQ(reply_count(r[4]), 604L);
}

TEST(PtuReplies, ResolutionIsAFraction) {
  const auto r = all("* 185.1428\r\n");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_DOUBLE_EQ(*reply_number(r[0]), 185.1428);
}

TEST(PtuReplies, EchoedCommandIsSeparatedFromTheReply) {
  const auto r = all("PP * 25\r\n");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].echo, "PP ");
  EXPECT_EQ(reply_number(r[0]), 25.0);
}

TEST(PtuReplies, ErrorsCarryTheirMessage) {
  const auto r = all("! Maximum allowable Pan position exceeded\r\n");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].kind, Reply::Kind::kError);
  EXPECT_EQ(r[0].text, "Maximum allowable Pan position exceeded");
}

TEST(PtuReplies, AlertsAreTakenOutWhereverTheyAppear) {
  const auto r = all("!P* 10\r\n!T!T!P!P*\r\n");
  ASSERT_EQ(r.size(), 7u);
  EXPECT_EQ(r[0].kind, Reply::Kind::kAlert);
  EXPECT_EQ(r[0].text, "P");
  EXPECT_EQ(reply_number(r[1]), 10.0);
  for (int i = 2; i < 6; ++i) EXPECT_EQ(r[i].kind, Reply::Kind::kAlert) << i;
  EXPECT_EQ(r[6].kind, Reply::Kind::kOk);
}

TEST(PtuReplies, PowerUpBannerLinesAreBanners) {
  const auto r = all("\r\nPan-Tilt Controller v3.02\r\nInitializing...\r\n* 0\r\n");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].kind, Reply::Kind::kBanner);
  EXPECT_EQ(r[1].text, "Initializing...");
  EXPECT_EQ(reply_number(r[2]), 0.0);
}

TEST(PtuReplies, ALineCutAnywhereWaitsForItsEnd) {
  const std::string text = "* -907\r\n";
  for (std::size_t cut = 0; cut < text.size() - 1; ++cut) {
    ReplyReader r;
    r.feed(text.substr(0, cut + 1));
    if (cut + 1 < text.size() - 1) {
      EXPECT_FALSE(r.next().has_value()) << cut;
    }
    r.feed(text.substr(cut + 1));
    auto x = r.next();
    ASSERT_TRUE(x.has_value()) << cut;
    EXPECT_EQ(reply_number(*x), -907.0);
  }
}

TEST(PtuReplies, GarbledNumbersAreNotNumbers) {
  for (const std::string bad : {"* 12\x83" "4\r\n", "* 1e999\r\n", "* \r\n", "* 12abc\r\n"}) {
    const auto r = all(bad);
    ASSERT_EQ(r.size(), 1u) << bad;
    EXPECT_FALSE(reply_number(r[0]).has_value()) << bad;
  }
}

TEST(PtuCommandParsing, NamesAndSignedNumbers) {
  auto c = parse_command("pp-1200");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->name, "PP");
  EXPECT_EQ(c->value, -1200);
  c = parse_command("TS+300");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->value, 300);
  EXPECT_FALSE(parse_command("12").has_value());
  EXPECT_FALSE(parse_command("PP12x").has_value());
  EXPECT_FALSE(parse_command("PP99999999999999999999").has_value());
}

}  // namespace
}  // namespace eyehand::rig::ptu

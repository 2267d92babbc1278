// Tracker packet parsers with good, bad and truncated packets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "device/TrackerPackets.h"

namespace osteon::device {
namespace {

// A frame as DTrack2 sends it (the layout of ART's manual and DTrackSDK): a tracked
// body, a lost one, and a Flystick2 with its trigger and the second button held
// and the joystick pushed right. The Flystick's last block holds its button word
// (3: buttons 0 and 1) and then its two controllers.
const std::string kDTrack =
    "fr 21753\r\n"
    "ts 39596.024000\r\n"
    "6dcal 2\r\n"
    "6d 2 [0 1.000][326.848 -187.216 -109.503 -160.4704 -3.6963 -7.0913]"
    "[0 1 0 -1 0 0 0 0 1] [1 -1.000][0 0 0 0 0 0][0 0 0 0 0 0 0 0 0]\r\n"
    "3d 1 [57 1.000][100 200 300]\r\n"
    "6df2 1 1 [0 0.950 6 2][332.36 -124.47 -21.31][1 0 0 0 1 0 0 0 1][3 0.750 -0.250]\r\n";

TEST(DTrackPacket, BodiesAndFlysticksWithPosesButtonsAndControllers) {
  auto f = parseDTrackPacket(kDTrack);
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_EQ(f->frame, 21753u);
  ASSERT_TRUE(f->timestamp_s);
  EXPECT_DOUBLE_EQ(*f->timestamp_s, 39596.024);
  ASSERT_EQ(f->bodies.size(), 2u);
  const DTrackBody& body = f->bodies[0];
  ASSERT_TRUE(body.pose);
  EXPECT_EQ(body.pose->translation_mm, (Vec3{326.848, -187.216, -109.503}));
  // Sent column by column: the body's x axis is (0, 1, 0), its y axis (−1, 0, 0).
  EXPECT_EQ(column(body.pose->rotation, 0), (Vec3{0, 1, 0}));
  EXPECT_EQ(column(body.pose->rotation, 1), (Vec3{-1, 0, 0}));
  EXPECT_EQ(f->bodies[1].id, 1);
  EXPECT_FALSE(f->bodies[1].pose);  // quality −1: not tracked

  ASSERT_EQ(f->flysticks.size(), 1u);
  const DTrackFlystick& stick = f->flysticks[0];
  EXPECT_DOUBLE_EQ(stick.quality, 0.95);
  ASSERT_TRUE(stick.pose);
  EXPECT_EQ(stick.pose->translation_mm, (Vec3{332.36, -124.47, -21.31}));
  EXPECT_EQ(stick.buttons, (std::vector<bool>{true, true, false, false, false, false}));
  EXPECT_EQ(stick.controllers, (std::vector<double>{0.75, -0.25}));
}

TEST(DTrackPacket, AnyNumberOfButtonWordsAndControllers) {
  // 40 buttons: two words (button 33 in bit 1 of the second); no controllers; and
  // a Flystick with no buttons and three controllers.
  auto f = parseDTrackPacket(
      "fr 5\n6df2 2 2 [0 1.000 40 0][1 2 3][1 0 0 0 1 0 0 0 1][1 2] "
      "[1 0.900 0 3][4 5 6][1 0 0 0 1 0 0 0 1][0.1 0.2 0.3]\n");
  ASSERT_TRUE(f) << f.error().message;
  ASSERT_EQ(f->flysticks.size(), 2u);
  const std::vector<bool>& b = f->flysticks[0].buttons;
  ASSERT_EQ(b.size(), 40u);
  EXPECT_TRUE(b[0]);
  EXPECT_TRUE(b[33]);
  EXPECT_EQ(std::count(b.begin(), b.end(), true), 2);
  EXPECT_TRUE(f->flysticks[0].controllers.empty());
  EXPECT_TRUE(f->flysticks[1].buttons.empty());
  EXPECT_EQ(f->flysticks[1].controllers, (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_TRUE(f->bad_lines.empty());
}

TEST(DTrackPacket, MalformedPacketsAreRefusedSayingWhichLine) {
  const std::pair<std::string, std::string> cases[] = {
      {"", "no 'fr' line"},
      {"hello world", "no 'fr' line"},
      {"fr x1\n", "fr line"},
      {"fr 1\nts noon\n", "ts line"},
  };
  for (const auto& [packet, why] : cases) {
    auto f = parseDTrackPacket(packet);
    ASSERT_FALSE(f) << packet;
    EXPECT_NE(f.error().message.find(why), std::string::npos) << f.error().message;
  }
}

TEST(DTrackPacket, ABadLineIsSkippedAndNamedTheOtherLinesKept) {
  const std::pair<std::string, std::string> bad_lines[] = {
      {"6d two [0 1][1 2 3 4 5 6][1 0 0 0 1 0 0 0 1]", "6d line: no body count"},
      {"6d 1 [0 1][1 2 3 4 5][1 0 0 0 1 0 0 0 1]", "6d line: body 1 of 1"},
      {"6d 1 [0 1][1 2 3 4 5 6][1 0 0 0 1 0 0 0 nan]", "6d line: body 1 of 1"},
      {"6df2 1 1 [0 1 6 2][1 2 3][1 0 0 0 1 0 0 0 1]", "6df2 line: flystick 1 of 1 is incomplete"},
      {"6df2 1 1 [0 1 6 2][1 2 3][1 0 0 0 1 0 0 0 1][1 0.5]", "2 button and controller values, but 1 button word"},
      // The two-block layout some readers expect is not DTrack2's.
      {"6df2 1 1 [0 1 6 2][1 2 3][1 0 0 0 1 0 0 0 1][1][0.5 0.5]", "1 button and controller values"},
      {"6df2 1 1 [0 1 6 0][1 2 3][1 0 0 0 1 0 0 0 1][-1]", "not a 32-bit number"},
      // Found by fuzz_dtrack_packet: a count beyond a long was cast (undefined behaviour).
      {"6df2 1 1 [0 1 4e110 0][1 2 3][1 0 0 0 1 0 0 0 1][1]", "not a whole number in range"},
      {"6df2 1 1 [0 1 2.5 0][1 2 3][1 0 0 0 1 0 0 0 1][1]", "not a whole number in range"},
      {"6d 1 [1e300 1][1 2 3 4 5 6][1 0 0 0 1 0 0 0 1]", "6d line: body 1 of 1 has no valid id"},
  };
  const std::string glasses = "6d 1 [3 1.000][10 20 1600 0 0 0][1 0 0 0 1 0 0 0 1]\n";
  for (const auto& [line, why] : bad_lines) {
    // The glasses' line comes after the bad one: it must survive it.
    auto f = parseDTrackPacket("fr 1\n" + line + "\n" + glasses);
    ASSERT_TRUE(f) << line << ": " << f.error().message;
    ASSERT_EQ(f->bad_lines.size(), 1u) << line;
    EXPECT_NE(f->bad_lines[0].find(why), std::string::npos) << f->bad_lines[0];
    ASSERT_FALSE(f->bodies.empty()) << line;
    EXPECT_EQ(f->bodies.back().id, 3);
    EXPECT_TRUE(f->flysticks.empty()) << line;
  }
}

TEST(DTrackPacket, EveryTruncationIsAFrameOrAnErrorNeverACrash) {
  size_t refused = 0, with_bad_lines = 0;
  for (size_t n = 0; n <= kDTrack.size(); ++n) {
    auto f = parseDTrackPacket(std::string_view(kDTrack).substr(0, n));
    if (!f) {
      ++refused;
      continue;
    }
    with_bad_lines += !f->bad_lines.empty();
    // Whatever parses holds only what the prefix held in full.
    EXPECT_LE(f->bodies.size(), 2u);
    EXPECT_LE(f->flysticks.size(), 1u);
  }
  EXPECT_GE(refused, 4u);           // "", "f", "fr", "fr ": no frame number yet
  EXPECT_GT(with_bad_lines, 100u);  // the cuts inside the 6d and 6df2 lines
}

std::vector<uint8_t> opentrackBytes(const std::array<double, 6>& v) {
  std::vector<uint8_t> bytes(48);
  for (size_t i = 0; i < 6; ++i) {
    uint64_t bits;
    std::memcpy(&bits, &v[i], 8);
    for (int b = 0; b < 8; ++b) bytes[8 * i + static_cast<size_t>(b)] = static_cast<uint8_t>(bits >> (8 * b));
  }
  return bytes;
}

TEST(OpentrackPacket, CentimetresAndDegreesBecomeMillimetresAndARotation) {
  const auto bytes = opentrackBytes({1.5, -2, 60, 90, 0, 0});
  auto pose = parseOpentrackPacket(bytes.data(), bytes.size());
  ASSERT_TRUE(pose) << pose.error().message;
  EXPECT_EQ(pose->translation_mm, (Vec3{15, -20, 600}));
  // Yaw 90° about the vertical (y): the head's forward (−z) turns to −x.
  const Vec3 forward = pose->rotation * Vec3{0, 0, -1};
  EXPECT_NEAR(forward[0], -1, 1e-12);
  EXPECT_NEAR(forward[2], 0, 1e-12);
  const auto pitched = opentrackBytes({0, 0, 0, 0, 30, 0});
  const Vec3 up = parseOpentrackPacket(pitched.data(), 48)->rotation * Vec3{0, 0, -1};
  EXPECT_NEAR(up[1], std::sin(30 * M_PI / 180), 1e-12);  // pitch up: forward rises
}

TEST(OpentrackPacket, WrongSizesAndNonFiniteValuesAreRefused) {
  const auto bytes = opentrackBytes({0, 0, 0, 0, 0, 0});
  for (size_t n : {0u, 1u, 47u}) EXPECT_FALSE(parseOpentrackPacket(bytes.data(), n)) << n;
  std::vector<uint8_t> longer = bytes;
  longer.push_back(0);
  auto r = parseOpentrackPacket(longer.data(), longer.size());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("49 bytes"), std::string::npos);
  const auto nan = opentrackBytes({0, 0, 0, std::nan(""), 0, 0});
  EXPECT_FALSE(parseOpentrackPacket(nan.data(), nan.size()));
}

}  // namespace
}  // namespace osteon::device

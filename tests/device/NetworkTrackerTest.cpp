// The network back-ends on loopback, fed by a sender the test runs.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <functional>
#include <thread>

#include "device/HeadFollower.h"
#include "device/NetworkTracker.h"
#include "device/TrackerFactory.h"

namespace osteon::device {
namespace {

class LoopbackSender {
 public:
  explicit LoopbackSender(uint16_t port) : socket_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    to_.sin_family = AF_INET;
    to_.sin_port = htons(port);
    to_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  }
  ~LoopbackSender() { ::close(socket_); }
  void send(const void* data, size_t size) {
    ::sendto(socket_, data, size, 0, reinterpret_cast<const sockaddr*>(&to_), sizeof to_);
  }
  void send(const std::string& text) { send(text.data(), text.size()); }

 private:
  int socket_;
  sockaddr_in to_{};
};

// Polls until `done` holds, for at most 5 s (the thread needs a moment; no timing is asserted).
DeviceState pollUntil(NetworkTracker& tracker, const std::function<bool(const DeviceState&)>& done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  DeviceState s = tracker.poll(0);
  while (!done(s) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    s = tracker.poll(0);
  }
  return s;
}

std::unique_ptr<NetworkTracker> openTracker(PacketDecoder decode) {
  NetworkTrackerParams p;
  p.protocol = decode == decodeDTrackPacket ? "DTrack2" : "opentrack";
  p.decode = decode;
  p.port = 0;
  p.loopback_only = true;
  p.lost_after_s = 0.3;
  p.head_body_id = 3;
  p.stylus_flystick_id = 1;
  p.tracker_to_display.translation_mm = {0, 0, -1000};  // tracker origin 1 m behind the screen
  auto tracker = NetworkTracker::open(p);
  EXPECT_TRUE(tracker) << tracker.error().message;
  return tracker ? std::move(*tracker) : nullptr;
}

TEST(NetworkTracker, DTrackGlassesAndFlystickArriveBadPacketsAreCountedAndDropped) {
  auto tracker = openTracker(decodeDTrackPacket);
  ASSERT_TRUE(tracker);
  EXPECT_FALSE(tracker->poll(0).connected);  // nothing sent yet
  LoopbackSender sender(tracker->port());
  sender.send("6d 1 [3 1.0][1 2 3]");  // no frame line, and truncated
  sender.send(std::string("\x01\x02\x03", 3));
  sender.send(
      "fr 7\r\nts 10.5\r\n6d 1 [3 1.000][10 20 1600 0 0 0][1 0 0 0 1 0 0 0 1]\r\n"
      "6df2 2 1 [1 1.000 4 0][5 6 1300][1 0 0 0 1 0 0 0 1][1]\r\n");
  const DeviceState s = pollUntil(*tracker, [](const DeviceState& d) { return d.packets == 1 && d.dropped == 2; });
  EXPECT_EQ(s.packets, 1u);
  EXPECT_EQ(s.dropped, 2u);
  EXPECT_TRUE(s.connected);
  ASSERT_TRUE(s.head);
  EXPECT_EQ(s.head->translation_mm, (Vec3{10, 20, 600}));  // calibrated into display space
  ASSERT_TRUE(s.stylus);
  EXPECT_EQ(s.stylus->translation_mm, (Vec3{5, 6, 300}));
  EXPECT_EQ(s.big_button, 1.0);  // the trigger
  EXPECT_FALSE(s.small_button);
  EXPECT_DOUBLE_EQ(s.time_s, 10.5);

  // Silence: the tracker is reported lost, and the last pose is still there.
  const DeviceState lost = pollUntil(*tracker, [](const DeviceState& d) { return !d.connected; });
  EXPECT_FALSE(lost.connected);
  EXPECT_TRUE(lost.head);
}

TEST(NetworkTracker, OpentrackHeadPoseArrives) {
  auto tracker = openTracker(decodeOpentrackPacket);
  ASSERT_TRUE(tracker);
  LoopbackSender sender(tracker->port());
  const double values[6] = {1, 2, 160, 0, 0, 0};  // cm and degrees; this machine is little-endian like opentrack
  uint8_t bytes[48];
  std::memcpy(bytes, values, sizeof bytes);
  sender.send(bytes, 47);  // truncated
  sender.send(bytes, 48);
  const DeviceState s = pollUntil(*tracker, [](const DeviceState& d) { return d.packets == 1 && d.dropped == 1; });
  EXPECT_EQ(s.dropped, 1u);
  ASSERT_TRUE(s.head);
  EXPECT_EQ(s.head->translation_mm, (Vec3{10, 20, 600}));
  EXPECT_FALSE(s.stylus);
}

// A Flystick datagram as ART's DTrack2 sends it at 60 Hz: the glasses (body 3) and
// Flystick 1 with 6 buttons and 2 controllers in one "[bt ct0 ct1]" block.
std::string flystickDatagram(int frame, double head_x_mm, uint32_t buttons) {
  return "fr " + std::to_string(frame) + "\r\nts 39596.024000\r\n6dcal 2\r\n" + "6d 1 [3 1.000][" +
         std::to_string(head_x_mm) +
         " 20 1600 0 0 0][1 0 0 0 1 0 0 0 1]\r\n"
         "6df2 1 1 [1 1.000 6 2][332.360 -124.474 1300][1 0 0 0 1 0 0 0 1][" +
         std::to_string(buttons) + " 0.50 -1.00]\r\n";
}

TEST(NetworkTracker, RealFlystickDatagramsGiveButtonsControllersAndTheGlasses) {
  auto tracker = openTracker(decodeDTrackPacket);
  ASSERT_TRUE(tracker);
  LoopbackSender sender(tracker->port());
  sender.send(flystickDatagram(1, 10, 2));  // button 1: the small one
  DeviceState s = pollUntil(*tracker, [](const DeviceState& d) { return d.packets == 1; });
  EXPECT_EQ(s.dropped, 0u);
  EXPECT_EQ(s.bad_lines, 0u);
  ASSERT_TRUE(s.head);
  EXPECT_EQ(s.head->translation_mm, (Vec3{10, 20, 600}));
  ASSERT_TRUE(s.stylus);
  EXPECT_EQ(s.stylus->translation_mm, (Vec3{332.36, -124.474, 300}));
  EXPECT_EQ(s.big_button, 0.0);
  EXPECT_TRUE(s.small_button);
  sender.send(flystickDatagram(2, 11, 1));  // the trigger: the big button
  s = pollUntil(*tracker, [](const DeviceState& d) { return d.packets == 2; });
  EXPECT_EQ(s.big_button, 1.0);
  EXPECT_FALSE(s.small_button);

  // A broken Flystick line costs only itself: the glasses still move.
  sender.send(
      "fr 3\r\n6d 1 [3 1.000][12 20 1600 0 0 0][1 0 0 0 1 0 0 0 1]\r\n"
      "6df2 1 1 [1 1.000 6 2][1 2 3][1 0 0 0 1 0 0 0 1][1 0.5]\r\n");
  s = pollUntil(*tracker, [](const DeviceState& d) { return d.packets == 3; });
  EXPECT_EQ(s.dropped, 0u);
  EXPECT_EQ(s.bad_lines, 1u);
  ASSERT_TRUE(s.head);
  EXPECT_EQ(s.head->translation_mm[0], 12);
}

TEST(NetworkTracker, DatagramsWithoutTheGlassesSayNoHeadBodyAndTheHeadGoesBackToRest) {
  auto tracker = openTracker(decodeDTrackPacket);
  ASSERT_TRUE(tracker);
  LoopbackSender sender(tracker->port());
  HeadFollowerParams params;
  params.rest.translation_mm = {0, 0, 650};
  params.screens.push_back({{-299, -168, 0}, {299, -168, 0}, {-299, 168, 0}});
  HeadFollower head(params);

  sender.send(flystickDatagram(1, 100, 0));
  DeviceState s = pollUntil(*tracker, [](const DeviceState& d) { return d.packets == 1; });
  EXPECT_EQ(head.update(s, 0).translation_mm, (Vec3{100, 20, 600}));
  EXPECT_EQ(head.source(), HeadSource::Tracked);

  // The glasses' body is out of sight (quality −1), the Flystick still seen.
  sender.send(
      "fr 2\r\n6d 1 [3 -1.000][0 0 0 0 0 0][0 0 0 0 0 0 0 0 0]\r\n"
      "6df2 1 1 [1 1.000 6 2][1 2 3][1 0 0 0 1 0 0 0 1][0 0 0]\r\n");
  s = pollUntil(*tracker, [](const DeviceState& d) { return d.packets == 2; });
  EXPECT_TRUE(s.connected);
  EXPECT_FALSE(s.head);
  EXPECT_EQ(head.update(s, 0.1).translation_mm, (Vec3{100, 20, 600}));  // held a moment
  EXPECT_EQ(head.source(), HeadSource::NoHeadBody);
  EXPECT_EQ(head.update(s, 10).translation_mm, params.rest.translation_mm);  // then back to rest

  // Silence: lost, and the head stays at rest (head_mm, as the config says).
  s = pollUntil(*tracker, [](const DeviceState& d) { return !d.connected; });
  EXPECT_EQ(head.update(s, 11).translation_mm, params.rest.translation_mm);
  EXPECT_EQ(head.source(), HeadSource::Lost);
}

TEST(NetworkTracker, OpentrackWithoutCalibrationHasItsZeroAtTheRestHeadAndMovesTheHead) {
  DisplayConfig display = singleScreenDisplay(598, 336, 650, 64, 1280, 800);
  display.tracker.type = "opentrack";
  display.tracker.port = 0;
  auto opened = device::openTracker(display, nullptr);
  ASSERT_TRUE(opened) << opened.error().message;
  auto* tracker = dynamic_cast<NetworkTracker*>(opened->get());
  ASSERT_TRUE(tracker);
  HeadFollowerParams params;
  params.rest.translation_mm = display.head_mm;
  params.screens.push_back(display.screens[0].corners);
  HeadFollower head(params);
  LoopbackSender sender(tracker->port());
  uint64_t sent = 0;
  for (const double x_cm : {0.0, 15.0, -15.0}) {
    const double values[6] = {x_cm, 0, 0, 0, 0, 0};  // opentrack's centred output: 0 at rest
    sender.send(values, sizeof values);
    ++sent;
    const DeviceState s = pollUntil(*tracker, [&](const DeviceState& d) { return d.packets == sent; });
    const Pose& h = head.update(s, static_cast<double>(sent));
    EXPECT_EQ(head.source(), HeadSource::Tracked);
    EXPECT_EQ(h.translation_mm, (Vec3{10 * x_cm, 0, 650}));
  }
}

TEST(NetworkTracker, OpentrackCalibratedOnTheScreenPlaneIsRefusedAsAHead) {
  // The old behaviour: opentrack's zero taken as the screen's centre.
  DisplayConfig display = singleScreenDisplay(598, 336, 650, 64, 1280, 800);
  display.tracker.type = "opentrack";
  display.tracker.port = 0;
  display.tracker.calibrated = true;  // tracker_to_display: the identity
  auto opened = device::openTracker(display, nullptr);
  ASSERT_TRUE(opened) << opened.error().message;
  auto* tracker = dynamic_cast<NetworkTracker*>(opened->get());
  HeadFollowerParams params;
  params.rest.translation_mm = display.head_mm;
  params.screens.push_back(display.screens[0].corners);
  HeadFollower head(params);
  LoopbackSender sender(tracker->port());
  const double values[6] = {0, 0, 0, 0, 0, 0};
  sender.send(values, sizeof values);
  const DeviceState s = pollUntil(*tracker, [](const DeviceState& d) { return d.packets == 1; });
  EXPECT_EQ(head.update(s, 0).translation_mm, display.head_mm);
  EXPECT_EQ(head.source(), HeadSource::Refused);
  EXPECT_EQ(head.refusedPoses(), 1u);
  EXPECT_EQ(head.lastRefusal(), "0 mm from the plane of screen 1");
}

TEST(NetworkTracker, ABusyPortIsRefusedNamingIt) {
  auto first = openTracker(decodeDTrackPacket);
  ASSERT_TRUE(first);
  NetworkTrackerParams p;
  p.port = first->port();
  p.loopback_only = true;
  auto second = NetworkTracker::open(p);
  ASSERT_FALSE(second);
  EXPECT_NE(second.error().message.find("UDP port " + std::to_string(first->port())), std::string::npos)
      << second.error().message;
}

TEST(NetworkTracker, ParametersOutsideTheirRangesAreRefusedBeforeAnyPortIsBound) {
  NetworkTrackerParams lost;
  lost.lost_after_s = 0;
  NetworkTrackerParams id;
  id.head_body_id = -1;
  NetworkTrackerParams skewed;
  skewed.tracker_to_display.rotation[0][0] = 2;
  for (NetworkTrackerParams p : {lost, id, skewed}) {
    p.port = 0;
    p.loopback_only = true;
    auto tracker = NetworkTracker::open(p);
    ASSERT_FALSE(tracker);
    EXPECT_EQ(tracker.error().message.find("DTrack2 tracker: "), 0u) << tracker.error().message;
  }
}

}  // namespace
}  // namespace osteon::device

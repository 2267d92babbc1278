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

#include "device/NetworkTracker.h"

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

std::unique_ptr<NetworkTracker> openTracker(NetworkProtocol protocol) {
  NetworkTrackerParams p;
  p.protocol = protocol;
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
  auto tracker = openTracker(NetworkProtocol::DTrack2);
  ASSERT_TRUE(tracker);
  EXPECT_FALSE(tracker->poll(0).connected);  // nothing sent yet
  LoopbackSender sender(tracker->port());
  sender.send("6d 1 [3 1.0][1 2 3]");  // no frame line, and truncated
  sender.send(std::string("\x01\x02\x03", 3));
  sender.send("fr 7\r\nts 10.5\r\n6d 1 [3 1.000][10 20 1600 0 0 0][1 0 0 0 1 0 0 0 1]\r\n"
              "6df2 2 1 [1 1.000 4 0][5 6 1300][1 0 0 0 1 0 0 0 1][1][]\r\n");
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
  auto tracker = openTracker(NetworkProtocol::Opentrack);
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

TEST(NetworkTracker, ABusyPortIsRefusedNamingIt) {
  auto first = openTracker(NetworkProtocol::DTrack2);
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

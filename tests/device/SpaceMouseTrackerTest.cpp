// The SpaceMouse back-end against a stand-in spacenavd: a UNIX socket that speaks
// the daemon's protocol (libspnav's protocol request answered with version 1,
// then events of eight 32-bit integers: 0 motion x y z rx ry rz period, 1 press
// and 2 release with the button's number), reached through $SPNAV_SOCKET.
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <thread>

#include "device/TrackerFactory.h"
#include "support/TempDir.h"

namespace osteon::device {
namespace {

constexpr int32_t kProtocolRequest = 0x7faa0000 | 0x5500 | 1;  // REQ_TAG | REQ_CHANGE_PROTO | version 1

class StandInDaemon {
 public:
  explicit StandInDaemon(const std::filesystem::path& path) : listener_(::socket(AF_UNIX, SOCK_STREAM, 0)) {
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::strncpy(address.sun_path, path.c_str(), sizeof address.sun_path - 1);
    EXPECT_EQ(::bind(listener_, reinterpret_cast<sockaddr*>(&address), sizeof address), 0) << std::strerror(errno);
    EXPECT_EQ(::listen(listener_, 1), 0);
    // The client's first word asks for protocol 1; the answer is the same word.
    server_ = std::thread([this] {
      client_ = ::accept(listener_, nullptr, nullptr);
      int32_t request = 0;
      if (::read(client_, &request, sizeof request) == sizeof request) {
        asked_ = request;
        (void)::write(client_, &request, sizeof request);
      }
    });
  }
  ~StandInDaemon() {
    if (server_.joinable()) server_.join();
    closeClient();
    ::close(listener_);
  }
  void handshake() {
    if (server_.joinable()) server_.join();
  }
  int32_t asked() const { return asked_; }
  void send(std::array<int32_t, 8> event) { ASSERT_EQ(::write(client_, event.data(), 32), 32); }
  void motion(int x, int y, int z, int rx, int ry, int rz) { send({0, x, y, z, rx, ry, rz, 16}); }
  void button(int number, bool pressed) { send({pressed ? 1 : 2, number, 0, 0, 0, 0, 0, 0}); }
  void closeClient() {
    if (client_ >= 0) ::close(client_);
    client_ = -1;
  }

 private:
  int listener_;
  int client_ = -1;
  int32_t asked_ = 0;
  std::thread server_;
};

// Polls at `now_s` until `events` have arrived (the socket needs a moment; no timing is asserted).
DeviceState pollUntil(TrackerDevice& tracker, double now_s, const std::function<bool(const DeviceState&)>& done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  DeviceState s = tracker.poll(now_s);
  while (!done(s) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    s = tracker.poll(now_s);
  }
  return s;
}

class SpaceMouseTracker : public ::testing::Test {
 protected:
  void SetUp() override { ::setenv("SPNAV_SOCKET", socket_path.c_str(), 1); }
  void TearDown() override { ::unsetenv("SPNAV_SOCKET"); }
  test::TempDir dir;
  std::filesystem::path socket_path = dir / "spnav.sock";
  DisplayConfig display = [] {
    DisplayConfig d = singleScreenDisplay(520, 320, 600, 64, 1280, 800);
    d.tracker.type = "spacemouse";
    return d;
  }();
};

TEST_F(SpaceMouseTracker, TheCapMovesAndTurnsTheStylusAtItsRateAndTheButtonsPress) {
  StandInDaemon daemon(socket_path);
  auto opened = openTracker(display, {});
  ASSERT_TRUE(opened) << opened.error().message;
  TrackerDevice& mouse = **opened;
  daemon.handshake();
  EXPECT_EQ(daemon.asked(), kProtocolRequest);
  EXPECT_NE(mouse.describe().find("SpaceMouse"), std::string::npos);

  DeviceState s = mouse.poll(0);
  ASSERT_TRUE(s.connected && s.stylus && s.head);
  EXPECT_EQ(s.head->translation_mm, display.head_mm);
  const Pose start = *s.stylus;
  EXPECT_NEAR(start.translation_mm[0], 0, 1e-9);  // under the screen's centre, as the desktop stylus starts
  EXPECT_NEAR(start.translation_mm[1], 0, 1e-9);

  // Full right for half a second: 100 mm at 200 mm/s; then full forward (away from
  // the user: the display's −z) for a quarter second: 50 mm.
  daemon.motion(350, 0, 0, 0, 0, 0);
  pollUntil(mouse, 0, [](const DeviceState& d) { return d.packets == 1; });
  s = mouse.poll(0.5);
  EXPECT_NEAR(s.stylus->translation_mm[0] - start.translation_mm[0], 100, 1e-9);
  daemon.motion(0, 0, 350, 0, 0, 0);
  pollUntil(mouse, 0.5, [](const DeviceState& d) { return d.packets == 2; });
  s = mouse.poll(0.75);
  EXPECT_NEAR(s.stylus->translation_mm[0] - start.translation_mm[0], 100, 1e-9);
  EXPECT_NEAR(s.stylus->translation_mm[2] - start.translation_mm[2], -50, 1e-9);

  // Half deflection about y for a second: 45 degrees about the display's up axis, the tip held.
  daemon.motion(0, 0, 0, 0, 175, 0);
  pollUntil(mouse, 0.75, [](const DeviceState& d) { return d.packets == 3; });
  const Vec3 tip = mouse.poll(0.75).stylus->translation_mm;
  s = mouse.poll(1.75);
  EXPECT_EQ(s.stylus->translation_mm, tip);
  const Mat3 turned = s.stylus->rotation * transposed(start.rotation);  // the turn in display axes
  EXPECT_NEAR(turned[0][0], std::cos(M_PI / 4), 1e-9);
  EXPECT_NEAR(turned[0][2], std::sin(M_PI / 4), 1e-9);
  EXPECT_NEAR(turned[1][1], 1, 1e-9);

  // Released (spacenavd sends zeros): it holds.
  daemon.motion(0, 0, 0, 0, 0, 0);
  pollUntil(mouse, 1.75, [](const DeviceState& d) { return d.packets == 4; });
  const Pose held = *mouse.poll(1.75).stylus;
  EXPECT_EQ(mouse.poll(5).stylus->translation_mm, held.translation_mm);

  daemon.button(0, true);
  s = pollUntil(mouse, 5, [](const DeviceState& d) { return d.packets == 5; });
  EXPECT_EQ(s.big_button, 1.0);
  daemon.button(1, true);
  daemon.button(0, false);
  s = pollUntil(mouse, 5, [](const DeviceState& d) { return d.packets == 7; });
  EXPECT_EQ(s.big_button, 0.0);
  EXPECT_TRUE(s.small_button);

  daemon.closeClient();  // the daemon stops
  s = pollUntil(mouse, 6, [](const DeviceState& d) { return !d.connected; });
  EXPECT_FALSE(s.connected);
}

TEST_F(SpaceMouseTracker, NoDaemonIsSaidAndOnlyOneOpensAtATime) {
  ::setenv("SPNAV_SOCKET", (dir / "nobody-listens.sock").c_str(), 1);
  if (std::filesystem::exists("/var/run/spnav.sock")) GTEST_SKIP() << "a real spacenavd runs on this machine";
  auto refused = openTracker(display, {});
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("spacenavd"), std::string::npos) << refused.error().message;

  ::setenv("SPNAV_SOCKET", socket_path.c_str(), 1);
  StandInDaemon daemon(socket_path);
  auto first = openTracker(display, {});
  ASSERT_TRUE(first) << first.error().message;
  auto second = openTracker(display, {});
  ASSERT_FALSE(second);
  EXPECT_NE(second.error().message.find("one is open already"), std::string::npos);
}

}  // namespace
}  // namespace osteon::device

// The SpaceMouse back-end: a 3Dconnexion SpaceMouse (or any 6-DOF cap spacenavd
// drives) moves the stylus, through the spacenavd daemon's socket (libspnav,
// which finds it by $SPNAV_SOCKET, /etc/spnavrc or /var/run/spnav.sock). The cap
// is a rate control: pushed fully (kFullScale) it moves the stylus tip at
// kFullSpeedMmPerS along the display's axes and turns it about the tip at
// kFullTurnDegPerS; left alone it holds. Button 0 is the big button (full
// pressure while held), button 1 the small one. The stylus starts where the
// desktop stylus does (under the centre of the first screen); the head stays at
// the config's head_mm. libspnav keeps one connection per process, so one
// SpaceMouse can be open at a time.

// libspnav's header brings Xlib's macros; they are undone before anything else
// is included (this file is built outside unity batches, CMakeLists.txt).
#include <spnav.h>
#undef None
#undef Status
#undef Bool
#undef True
#undef False
#undef Success
#undef Always

#include <sys/socket.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <optional>

#include "device/DesktopTracker.h"
#include "device/TrackerBackends.h"

namespace osteon::device {
namespace {

constexpr double kFullScale = 350;  // spacenavd's reading at full deflection (SpaceNavigator, SpaceMouse)
constexpr double kFullSpeedMmPerS = 200;
constexpr double kFullTurnDegPerS = 90;
constexpr double kReachMm = 1000;  // the tip stays this near its start along each axis

std::atomic<bool> g_open{false};  // libspnav's one connection

class SpaceMouseTracker : public TrackerDevice {
 public:
  explicit SpaceMouseTracker(const DisplayConfig& display) {
    state_.connected = true;
    state_.head = Pose{kIdentity3, display.head_mm};
    state_.stylus = DesktopTracker(display).poll(0).stylus;
    start_mm_ = state_.stylus->translation_mm;
  }
  ~SpaceMouseTracker() override {
    spnav_close();
    g_open = false;
  }

  DeviceState poll(double now_s) override {
    const double dt = last_poll_s_ ? std::max(0.0, now_s - *last_poll_s_) : 0.0;
    last_poll_s_ = now_s;
    move(dt);
    readEvents();
    state_.time_s = now_s;
    return state_;
  }
  std::string describe() const override { return "SpaceMouse (spacenavd): the cap moves the stylus"; }

 private:
  // The cap's deflection, held since the last event, moves the stylus for `dt` seconds.
  void move(double dt) {
    if (dt <= 0 || !state_.connected) return;
    // spacenavd's axes: x right, y up, z away from the user; the display's z comes towards the viewer.
    const Vec3 velocity = (kFullSpeedMmPerS / kFullScale) * Vec3{axes_[0], axes_[1], -axes_[2]};
    const Vec3 turn = (kFullTurnDegPerS * M_PI / 180 / kFullScale) * Vec3{axes_[3], axes_[4], -axes_[5]};
    Pose& stylus = *state_.stylus;
    for (int i = 0; i < 3; ++i)
      stylus.translation_mm[i] =
          std::clamp(stylus.translation_mm[i] + velocity[i] * dt, start_mm_[i] - kReachMm, start_mm_[i] + kReachMm);
    if (const double rate = norm(turn); rate > 0)
      stylus.rotation = axisAngleRotation(turn, rate * dt) * stylus.rotation;
  }

  void readEvents() {
    char probe;
    if (::recv(spnav_fd(), &probe, 1, MSG_PEEK | MSG_DONTWAIT) == 0) {  // the daemon has gone
      state_.connected = false;
      axes_ = {0, 0, 0, 0, 0, 0};
      return;
    }
    spnav_event event;
    while (spnav_poll_event(&event) > 0) {
      ++state_.packets;
      if (event.type == SPNAV_EVENT_MOTION) {
        axes_ = {static_cast<double>(event.motion.x),  static_cast<double>(event.motion.y),
                 static_cast<double>(event.motion.z),  static_cast<double>(event.motion.rx),
                 static_cast<double>(event.motion.ry), static_cast<double>(event.motion.rz)};
      } else if (event.type == SPNAV_EVENT_BUTTON) {
        if (event.button.bnum == 0) state_.big_button = event.button.press ? 1.0 : 0.0;
        if (event.button.bnum == 1) state_.small_button = event.button.press != 0;
      }
    }
  }

  DeviceState state_;
  Vec3 start_mm_{0, 0, 0};
  std::array<double, 6> axes_{0, 0, 0, 0, 0, 0};  // x, y, z, rx, ry, rz as spacenavd reports them
  std::optional<double> last_poll_s_;
};

Expected<std::unique_ptr<TrackerDevice>> openSpaceMouse(const DisplayConfig& display, const TimelineReader&) {
  if (g_open.exchange(true)) return badInput("SpaceMouse: one is open already (libspnav has one connection)");
  if (spnav_open() == -1) {
    g_open = false;
    return badInput(
        "SpaceMouse: cannot reach the spacenavd daemon ($SPNAV_SOCKET, /etc/spnavrc's socket or "
        "/var/run/spnav.sock); is spacenavd running?");
  }
  return std::unique_ptr<TrackerDevice>(new SpaceMouseTracker(display));
}

}  // namespace

namespace detail {
extern const TrackerBackend kSpaceMouseBackend{"spacemouse", "spacenav", TrackerArgument::None,
                                               "a 3Dconnexion SpaceMouse through spacenavd moves the stylus",
                                               openSpaceMouse};
}  // namespace detail

}  // namespace osteon::device

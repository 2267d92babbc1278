#pragma once
// Where the viewer's head is, frame by frame, from what the tracker says. While
// the glasses are tracked: their pose. While they are not (the tracker is lost,
// or it sends but without the glasses' body): the last pose held for a moment (a
// hand passing in front of a camera), then eased back to the display config's
// rest head (head_mm), as the config promises — never a jump. A pose that cannot
// be a head (on or behind a screen, as an uncalibrated opentrack sends) is refused
// and counted, and the head behaves as if the glasses were not seen.

#include <cstdint>
#include <string>
#include <vector>

#include "common/Pose.h"
#include "device/OffAxisProjection.h"
#include "device/TrackerDevice.h"

namespace osteon::device {

enum class HeadSource {
  Tracked,     // the glasses' pose
  NotTracked,  // no tracker, or it never saw the glasses: the rest head
  NoHeadBody,  // the tracker sends, but not the glasses' body
  Lost,        // the tracker is silent
  Refused,     // the tracker's head pose is on or behind a screen
};

struct HeadFollowerParams {
  Pose rest;                              // head_mm, looking along display −z
  std::vector<ScreenRect> screens;        // a head must be in front of every one
  std::vector<std::string> screen_names;  // for messages; "screen N" where missing
  double hold_s = 0.25;                   // how long the last pose is kept …
  double return_s = 1.0;                  // … before easing back to rest over this long
  double min_screen_distance_mm = 50;     // nearer than this to a screen's plane: not a head
};

class HeadFollower {
 public:
  explicit HeadFollower(HeadFollowerParams params);

  // The head for this frame's poll of the tracker, at `time_s` (seconds, not decreasing).
  const Pose& update(const DeviceState& state, double time_s);

  const Pose& head() const { return head_; }
  HeadSource source() const { return source_; }
  uint64_t refusedPoses() const { return refused_; }
  // Why the newest refused pose was refused ("120 mm behind screen 'front'"); empty when none was.
  const std::string& lastRefusal() const { return last_refusal_; }

 private:
  // Why `p` cannot be a head (on or behind a screen, not finite); empty when it can.
  std::string refusalOf(const Vec3& p) const;

  HeadFollowerParams params_;
  Pose head_;
  Pose leaving_from_;             // the head when the glasses were last seen
  double untracked_since_s_ = 0;  // when the glasses went out of sight
  bool was_tracked_ = false;
  HeadSource source_ = HeadSource::NotTracked;
  uint64_t refused_ = 0;
  std::string last_refusal_;
};

// "tracked", "no head body (glasses not seen)", … for the overlay's tracker line.
const char* describe(HeadSource source);

}  // namespace osteon::device

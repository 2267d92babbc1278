#include "device/HeadFollower.h"

#include <cmath>

#include "common/PoseBlend.h"

namespace osteon::device {

HeadFollower::HeadFollower(HeadFollowerParams params) : params_(std::move(params)), head_(params_.rest) {}

std::string HeadFollower::refusalOf(const Vec3& p) const {
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) return "not a finite position";
  for (size_t s = 0; s < params_.screens.size(); ++s) {
    const double d = distanceToScreen(params_.screens[s], p);
    if (d > params_.min_screen_distance_mm) continue;
    const long mm = std::lround(std::abs(d));
    const std::string screen = s < params_.screen_names.size() && !params_.screen_names[s].empty()
                                   ? "screen '" + params_.screen_names[s] + "'"
                                   : "screen " + std::to_string(s + 1);
    return d < 0 ? std::to_string(mm) + " mm behind " + screen : std::to_string(mm) + " mm from the plane of " + screen;
  }
  return "";
}

const Pose& HeadFollower::update(const DeviceState& state, double time_s) {
  const bool seen = state.connected && state.head;
  const std::string refusal = seen ? refusalOf(state.head->translation_mm) : "";
  if (!refusal.empty()) {
    last_refusal_ = refusal;
    ++refused_;
  }
  if (seen && refusal.empty()) {
    head_ = *state.head;
    source_ = HeadSource::Tracked;
    was_tracked_ = true;
    return head_;
  }
  if (!was_tracked_) {
    // Nothing to hold: the rest head, as before the glasses were ever seen.
    head_ = params_.rest;
  } else {
    if (source_ == HeadSource::Tracked) {
      leaving_from_ = head_;
      untracked_since_s_ = time_s;
    }
    const double easing = (time_s - untracked_since_s_ - params_.hold_s) / params_.return_s;
    head_ = blendPoses(leaving_from_, params_.rest, smoothStep(easing));
  }
  source_ = seen               ? HeadSource::Refused
            : !state.connected ? (was_tracked_ || state.packets ? HeadSource::Lost : HeadSource::NotTracked)
                               : HeadSource::NoHeadBody;
  return head_;
}

const char* describe(HeadSource source) {
  switch (source) {
    case HeadSource::Tracked:
      return "head tracked";
    case HeadSource::NotTracked:
      return "head at rest";
    case HeadSource::NoHeadBody:
      return "no head body (glasses not seen), head back to rest";
    case HeadSource::Lost:
      return "head back to rest";
    case HeadSource::Refused:
      return "head pose refused";
  }
  return "";
}

}  // namespace osteon::device

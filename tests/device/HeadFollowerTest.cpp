// The head the viewer uses, frame by frame, as the glasses come and go.
#include <gtest/gtest.h>

#include <algorithm>

#include "common/Vec3.h"
#include "device/HeadFollower.h"

namespace osteon::device {
namespace {

HeadFollowerParams monitorAt650() {
  HeadFollowerParams p;
  p.rest.translation_mm = {0, 0, 650};
  p.screens.push_back({{-299, -168, 0}, {299, -168, 0}, {-299, 168, 0}});
  return p;
}

DeviceState glassesAt(const Vec3& p_mm) {
  DeviceState s;
  s.connected = true;
  s.head = Pose{kIdentity3, p_mm};
  return s;
}

TEST(HeadFollower, WithoutATrackerTheHeadIsAtRest) {
  HeadFollower head(monitorAt650());
  EXPECT_EQ(head.update(DeviceState{}, 0).translation_mm, (Vec3{0, 0, 650}));
  EXPECT_EQ(head.source(), HeadSource::NotTracked);
}

TEST(HeadFollower, LostGlassesAreHeldAMomentThenEaseBackToRestWithoutAJump) {
  const HeadFollowerParams params = monitorAt650();
  HeadFollower head(params);
  const Vec3 seen{200, 100, 500};
  const Pose turned{axisAngleRotation({0, 1, 0}, 0.6), seen};
  DeviceState tracked = glassesAt(seen);
  tracked.head = turned;
  head.update(tracked, 0);
  DeviceState lost = tracked;
  lost.connected = false;  // the tracker's last sample is still there: it must not be used
  const double frame_s = 1.0 / 60;
  double largest_step = 0, largest_turn = 0;
  Pose previous = head.head();
  for (int f = 1; f <= 120; ++f) {
    const Pose& now = head.update(lost, f * frame_s);
    if (f * frame_s < params.hold_s - 1e-9) {
      EXPECT_EQ(now.translation_mm, seen) << "frame " << f;
    }
    largest_step = std::max(largest_step, norm(now.translation_mm - previous.translation_mm));
    largest_turn = std::max(largest_turn, rotationAngle(transposed(previous.rotation) * now.rotation));
    previous = now;
  }
  EXPECT_EQ(head.source(), HeadSource::Lost);
  // Back at rest after hold_s + return_s (1.25 s < 2 s) …
  EXPECT_LT(norm(head.head().translation_mm - params.rest.translation_mm), 1e-9);
  EXPECT_LT(rotationAngle(head.head().rotation), 1e-6);
  // … and no frame moved more than the steepest part of the easing allows (1.5 × average).
  const double distance = norm(seen - params.rest.translation_mm);
  EXPECT_LE(largest_step, 1.5 * distance * frame_s / params.return_s + 1e-9);
  EXPECT_LE(largest_turn, 1.5 * 0.6 * frame_s / params.return_s + 1e-9);
  EXPECT_GT(largest_step, 0);

  // The glasses seen again: the head is theirs at once.
  EXPECT_EQ(head.update(glassesAt({-50, 0, 700}), 3).translation_mm, (Vec3{-50, 0, 700}));
  EXPECT_EQ(head.source(), HeadSource::Tracked);
}

TEST(HeadFollower, SamplesWithoutTheHeadBodyAreToldApartFromSilence) {
  HeadFollower head(monitorAt650());
  head.update(glassesAt({0, 0, 600}), 0);
  DeviceState no_glasses;
  no_glasses.connected = true;
  no_glasses.packets = 10;
  head.update(no_glasses, 0.1);
  EXPECT_EQ(head.source(), HeadSource::NoHeadBody);
  EXPECT_EQ(describe(head.source()), std::string("no head body (glasses not seen), head back to rest"));
  no_glasses.connected = false;
  head.update(no_glasses, 0.2);
  EXPECT_EQ(head.source(), HeadSource::Lost);
}

TEST(HeadFollower, PosesOnOrBehindAScreenAreRefusedAndCounted) {
  HeadFollower head(monitorAt650());
  head.update(glassesAt({0, 0, 600}), 0);
  head.update(glassesAt({0, 0, -120}), 0.1);
  EXPECT_EQ(head.source(), HeadSource::Refused);
  EXPECT_EQ(head.refusedPoses(), 1u);
  EXPECT_EQ(head.lastRefusal(), "120 mm behind screen 1");
  EXPECT_EQ(head.head().translation_mm, (Vec3{0, 0, 600}));  // held, as for unseen glasses
  head.update(glassesAt({0, 0, 20}), 0.2);
  EXPECT_EQ(head.refusedPoses(), 2u);
  EXPECT_EQ(head.lastRefusal(), "20 mm from the plane of screen 1");
  head.update(glassesAt({0, 0, 60}), 0.3);
  EXPECT_EQ(head.source(), HeadSource::Tracked);
}

}  // namespace
}  // namespace osteon::device

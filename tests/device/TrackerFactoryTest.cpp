// Choosing and opening a tracker back-end, without OSG and without files.
#include "device/TrackerFactory.h"

#include <gtest/gtest.h>

#include "device/DesktopTracker.h"
#include "device/SimulatedTracker.h"

namespace osteon::device {
namespace {

TEST(TrackerFactory, ASpecSetsTheKindAndKeepsTheCalibration) {
  TrackerConfig base;
  base.head_body_id = 3;
  auto dtrack = parseTrackerSpec("dtrack:5001", base);
  ASSERT_TRUE(dtrack) << dtrack.error().message;
  EXPECT_EQ(dtrack->type, "dtrack");
  EXPECT_EQ(dtrack->port, 5001);
  EXPECT_EQ(dtrack->head_body_id, 3);
  auto simulated = parseTrackerSpec("simulated:walk.timeline.json", base);
  ASSERT_TRUE(simulated);
  EXPECT_EQ(simulated->timeline, "walk.timeline.json");
  for (const char* bad : {"vicon", "dtrack:0", "opentrack:70000", "dtrack:port", "simulated"}) {
    auto refused = parseTrackerSpec(bad, base);
    ASSERT_FALSE(refused) << bad;
    EXPECT_NE(refused.error().message.find("--tracker"), std::string::npos) << refused.error().message;
  }
}

TEST(TrackerFactory, OpensTheBackEndTheConfigNames) {
  DisplayConfig display = singleScreenDisplay(520, 320, 600, 64, 1280, 800);
  auto none = openTracker(display, {});
  ASSERT_TRUE(none);
  EXPECT_EQ(none->get(), nullptr);

  display.tracker.type = "desktop";
  auto desktop = openTracker(display, {});
  ASSERT_TRUE(desktop);
  EXPECT_NE(dynamic_cast<DesktopTracker*>(desktop->get()), nullptr);

  display.tracker.type = "simulated";
  display.tracker.timeline = "walk.timeline.json";
  std::filesystem::path asked;
  auto simulated = openTracker(display, [&](const std::filesystem::path& p) -> Expected<std::vector<TimelineKey>> {
    asked = p;
    TimelineKey key;
    key.head = Pose{kIdentity3, {0, 0, 500}};
    return std::vector<TimelineKey>{key};
  });
  ASSERT_TRUE(simulated) << simulated.error().message;
  EXPECT_EQ(asked, "walk.timeline.json");
  ASSERT_NE(dynamic_cast<SimulatedTracker*>(simulated->get()), nullptr);
  EXPECT_EQ((*simulated)->poll(0).head->translation_mm, (Vec3{0, 0, 500}));

  auto unreadable = openTracker(display, [](const std::filesystem::path& p) -> Expected<std::vector<TimelineKey>> {
    return badInput(p.string() + ": no such file");
  });
  ASSERT_FALSE(unreadable);
  EXPECT_NE(unreadable.error().message.find("walk.timeline.json"), std::string::npos);
}

}  // namespace
}  // namespace osteon::device

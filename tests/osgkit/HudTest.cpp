// The overlay's text: the distance table's columns line up whatever each row says,
// and with many bones it shows the pairs that matter and counts the rest.
#include <gtest/gtest.h>

#include "common/Text.h"
#include "osgkit/Hud.h"

namespace osteon::osgkit {
namespace {

TEST(Hud, TheTablesRowsAreAllAsWideSoItsColumnsLineUp) {
  collision::ProximityReport report;
  collision::PairProximity apart, overlapping, inside;
  apart.a = 0, apart.b = 1, apart.distance_mm = 12.345;
  overlapping.a = 1, overlapping.b = 2, overlapping.intersecting = true;
  overlapping.overlapping_triangles.resize(27);
  overlapping.penetration_mm = 0.8149, overlapping.overlap_ml = 0.1234;
  inside.a = 0, inside.b = 2, inside.inside = true, inside.penetration_mm = 3, inside.overlap_ml = 2;
  report.pairs = {apart, overlapping, inside};
  const std::string table = Hud::distanceTable(report, {"femur", "tibia", "fibula"});
  const std::vector<std::string> rows = split(table.substr(0, table.size() - 1), '\n');
  ASSERT_EQ(rows.size(), 3u) << table;
  EXPECT_EQ(rows[0], "femur - tibia                                            12.35 mm");
  EXPECT_EQ(rows[1], "tibia - fibula  overlap 0.81 mm deep, 0.123 mL, 27 triangle pairs");
  EXPECT_EQ(rows[2], "femur - fibula                      inside 3.00 mm deep, 2.000 mL");
  for (const std::string& row : rows) EXPECT_EQ(row.size(), rows[1].size()) << row;
}

// Twenty bones apart by 20, 19, ... 1 mm, and one overlapping pair last.
collision::ProximityReport manyPairs(std::vector<std::string>& names) {
  collision::ProximityReport report;
  for (int i = 0; i < 21; ++i) names.push_back("b" + std::to_string(i));
  for (int i = 0; i < 20; ++i) {
    collision::PairProximity p;
    p.a = i, p.b = i + 1, p.distance_mm = 20 - i;
    report.pairs.push_back(p);
  }
  collision::PairProximity deep;
  deep.a = 0, deep.b = 20, deep.inside = true, deep.penetration_mm = 2, deep.overlap_ml = 1;
  report.pairs.push_back(deep);
  return report;
}

TEST(Hud, WithMorePairsThanRowsTheTableShowsTheOverlappingThenTheNearestAndCountsTheRest) {
  std::vector<std::string> names;
  const collision::ProximityReport report = manyPairs(names);
  const std::string table = Hud::distanceTable(report, names, 5);
  const std::vector<std::string> rows = split(table.substr(0, table.size() - 1), '\n');
  ASSERT_EQ(rows.size(), 6u) << table;
  EXPECT_NE(rows[0].find("b0 - b20"), std::string::npos) << table;
  EXPECT_NE(rows[1].find("b19 - b20"), std::string::npos) << table;  // 1 mm
  EXPECT_NE(rows[4].find("b16 - b17"), std::string::npos) << table;  // 4 mm
  EXPECT_EQ(rows[5], "and 16 more pairs, 5.00 mm or more apart");
}

TEST(Hud, WhenEveryPairFitsTheTableKeepsTheReportsOrder) {
  std::vector<std::string> names;
  const collision::ProximityReport report = manyPairs(names);
  const std::vector<std::string> rows = split(Hud::distanceTable(report, names, 21), '\n');
  ASSERT_GE(rows.size(), 21u);
  EXPECT_EQ(rows[0].rfind("b0 - b1 ", 0), 0u) << rows[0];
  EXPECT_EQ(rows[20].rfind("b0 - b20", 0), 0u) << rows[20];
  EXPECT_EQ(Hud::distanceTable(report, names, 0), Hud::distanceTable(report, names, 21));
}

}  // namespace
}  // namespace osteon::osgkit

// The overlay's text: the distance table's columns line up whatever each row says.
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

}  // namespace
}  // namespace osteon::osgkit

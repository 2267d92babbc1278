#include "segmentation/Contours.h"

#include <gtest/gtest.h>

#include <cmath>

#include "segmentation/ContourFilling.h"

namespace osteon::segmentation {
namespace {

// A field sampled from f(x, y) on width × height pixels.
template <class F>
std::vector<float> sample(int64_t width, int64_t height, F f) {
  std::vector<float> v(static_cast<size_t>(width * height));
  for (int64_t y = 0; y < height; ++y)
    for (int64_t x = 0; x < width; ++x) v[static_cast<size_t>(y * width + x)] = static_cast<float>(f(x, y));
  return v;
}

// Each point is at most one pixel diagonal from the next, the last from the first.
void expectClosed(const Contour& c) {
  ASSERT_GE(c.points.size(), 4u);
  for (size_t i = 0; i < c.points.size(); ++i) {
    const Point2& a = c.points[i];
    const Point2& b = c.points[(i + 1) % c.points.size()];
    EXPECT_LE(std::hypot(a.x - b.x, a.y - b.y), 1.5) << "gap after point " << i;
  }
}

class BothMethods : public testing::TestWithParam<ContourMethod> {};

std::string methodName(const testing::TestParamInfo<ContourMethod>& param) {
  return param.param == ContourMethod::MarchingSquares ? "MarchingSquares" : "EdgeTracking";
}

TEST_P(BothMethods, RingGivesOneExternalAndOneInnerContour) {
  // Bone between radius 4 and 9 around (15, 15): 1000 HU, else 0.
  const auto v = sample(30, 30, [](int64_t x, int64_t y) {
    const double r = std::hypot(x - 15.0, y - 15.0);
    return r >= 4 && r <= 9 ? 1000 : 0;
  });
  const std::vector<Contour> contours = extractContours({v.data(), 30, 30, 500}, GetParam());
  ASSERT_EQ(contours.size(), 2u);
  for (const Contour& c : contours) expectClosed(c);
  const std::vector<bool> external = classifyExternal(contours);
  EXPECT_NE(external[0], external[1]);
  const Contour& outer = external[0] ? contours[0] : contours[1];
  const Contour& inner = external[0] ? contours[1] : contours[0];
  EXPECT_GT(outer.area(), inner.area());
  EXPECT_TRUE(insidePolygon(outer, {15, 15}));
  EXPECT_TRUE(insidePolygon(inner, {15, 15}));
  EXPECT_FALSE(insidePolygon(outer, {1, 1}));
}

TEST_P(BothMethods, SubPixelVerticesFollowTheLevelOfASmoothField) {
  // A smooth bump whose 500 HU level is the circle of radius 6.5 around (20, 20).
  const auto v = sample(40, 40, [](int64_t x, int64_t y) { return 1000 - 500 * std::hypot(x - 20.0, y - 20.0) / 6.5; });
  const std::vector<Contour> contours = extractContours({v.data(), 40, 40, 500}, GetParam());
  ASSERT_EQ(contours.size(), 1u);
  expectClosed(contours[0]);
  for (const Point2& p : contours[0].points) EXPECT_NEAR(std::hypot(p.x - 20, p.y - 20), 6.5, 0.05);
  EXPECT_NEAR(contours[0].area(), M_PI * 6.5 * 6.5, 0.02 * M_PI * 6.5 * 6.5);
}

TEST_P(BothMethods, DiagonalNeighboursAreOneRegionAndTheBorderClosesContours) {
  // Pixels touching only at a corner (8-connected, as regions grow), one of them
  // on the image border.
  const std::vector<float> v{1000, 0,    0,  //
                             0,    1000, 0,  //
                             0,    0,    0};
  const std::vector<Contour> contours = extractContours({v.data(), 3, 3, 500}, GetParam());
  ASSERT_EQ(contours.size(), 1u);
  expectClosed(contours[0]);
}

TEST_P(BothMethods, SeparateBlobsGiveSeparateExternalContours) {
  const auto v = sample(30, 12, [](int64_t x, int64_t y) {
    return std::hypot(x - 6.0, y - 6.0) <= 4 || std::hypot(x - 22.0, y - 6.0) <= 4 ? 1000 : 0;
  });
  const std::vector<Contour> contours = extractContours({v.data(), 30, 12, 500}, GetParam());
  ASSERT_EQ(contours.size(), 2u);
  EXPECT_EQ(classifyExternal(contours), (std::vector<bool>{true, true}));
}

INSTANTIATE_TEST_SUITE_P(Contours, BothMethods,
                         testing::Values(ContourMethod::MarchingSquares, ContourMethod::EdgeTracking), methodName);

TEST(Contours, MarchingSquaresAndEdgeTrackingAgree) {
  // An irregular shape with holes and islands: both methods must find the same
  // loops through the same vertices.
  const auto v = sample(
      64, 48, [](int64_t x, int64_t y) { return 600 + 700 * std::sin(x * 0.37) * std::cos(y * 0.29 + 0.2 * x); });
  std::vector<Contour> a = marchingSquares({v.data(), 64, 48, 500});
  std::vector<Contour> b = trackEdges({v.data(), 64, 48, 500});
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 5u);
  double area_a = 0, area_b = 0;
  size_t points_a = 0, points_b = 0;
  for (const Contour& c : a) area_a += c.area(), points_a += c.points.size();
  for (const Contour& c : b) area_b += c.area(), points_b += c.points.size();
  EXPECT_EQ(points_a, points_b);
  EXPECT_NEAR(area_a, area_b, 1e-6);
}

TEST(ContourClassification, IslandInAHoleIsExternalAgain) {
  // Disc r ≤ 3 (island) inside a hole 3 < r < 6 inside a disc r ≤ 10.
  const auto v = sample(30, 30, [](int64_t x, int64_t y) {
    const double r = std::hypot(x - 15.0, y - 15.0);
    return r <= 3 || (r >= 6 && r <= 10) ? 1000 : 0;
  });
  const std::vector<Contour> contours = marchingSquares({v.data(), 30, 30, 500});
  ASSERT_EQ(contours.size(), 3u);
  const std::vector<bool> external = classifyExternal(contours);
  EXPECT_EQ(std::count(external.begin(), external.end(), true), 2);
}

}  // namespace
}  // namespace osteon::segmentation

#include "actpoly/plot/heat_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "png_pixels.h"

namespace actpoly {
namespace {

// A disc of values rising to the right, NaN outside it: coloured cells,
// grey cells, and the disc's rim drawn black.
HeatMap Disc() {
  HeatMap map;
  map.title = "disc";
  map.value_label = "the x coordinate [m]";
  map.x = Eigen::VectorXd::LinSpaced(41, -1.0, 1.0);
  map.y = Eigen::VectorXd::LinSpaced(41, -1.0, 1.0);
  map.values.resize(41, 41);
  for (int r = 0; r < 41; ++r) {
    for (int c = 0; c < 41; ++c) {
      const double x = map.x[c], y = map.y[r];
      map.values(r, c) = x * x + y * y <= 0.8 ? x : std::numeric_limits<double>::quiet_NaN();
    }
  }
  map.marker = Eigen::Vector2d(0.0, 0.0);
  map.marker_label = "centre";
  return map;
}

TEST(HeatMapTest, ValuesAreColouredAndWhereTheyEndIsOutlined) {
  const std::string path = ::testing::TempDir() + "heat_map_test.png";
  DrawHeatMap(Disc(), path);
  const auto count = [&](auto keep) { return testing::ReadPng(path, keep).count; };
  EXPECT_GT(count([](int r, int g, int b) { return r > 200 && g > 180 && b < 80; }), 2000);  // yellow: the largest
  EXPECT_GT(count([](int r, int g, int b) { return r < 90 && g < 40 && b > 60; }), 2000);    // dark: the least
  EXPECT_GT(count([](int r, int g, int b) { return r == g && g == b && r > 215 && r < 235; }), 20000);  // no value
  // The rim: more black than the same map defined everywhere (frame only).
  const auto black = [](int r, int g, int b) { return r < 20 && g < 20 && b < 20; };
  const int with_rim = count(black);
  HeatMap full = Disc();
  for (int r = 0; r < 41; ++r) full.values.row(r) = full.x.transpose();
  const std::string full_path = ::testing::TempDir() + "heat_map_full.png";
  DrawHeatMap(full, full_path);
  EXPECT_GT(with_rim, testing::ReadPng(full_path, black).count + 300);
}

TEST(HeatMapTest, BadMapsAreRefused) {
  const std::string png = ::testing::TempDir() + "heat_map_bad.png";
  HeatMap map = Disc();
  map.values.conservativeResize(40, 41);
  EXPECT_THROW(DrawHeatMap(map, png), std::invalid_argument);
  map = Disc();
  map.values.setConstant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(DrawHeatMap(map, png), std::invalid_argument);
  EXPECT_THROW(DrawHeatMap(Disc(), "heat_map_bad.jpg"), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly

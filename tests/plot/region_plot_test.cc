#include "actpoly/plot/region_plot.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "png_pixels.h"

namespace actpoly {
namespace {

RegionPlot Square() {
  RegionPlot plot;
  plot.title = "test";
  Eigen::Matrix2Xd square(2, 4);
  square << -0.3, 0.3, 0.3, -0.3, -0.2, -0.2, 0.2, 0.2;
  plot.regions.push_back({"square", square, {0.1, 0.6, 0.2}});
  plot.feet = square;
  plot.foot_names = {"a", "b", "c", "d"};
  plot.com = Eigen::Vector2d(0.05, 0.0);
  plot.com_label = "CoM";
  plot.width = 640;
  plot.height = 480;
  return plot;
}

TEST(RegionPlotTest, PngHasTheRequestedSizeAndIsNotBlank) {
  const std::string path = ::testing::TempDir() + "region_plot_test.png";
  DrawRegionPlot(Square(), path);
  // The green region (translucent).
  const testing::PngPixels png = testing::ReadPng(path, [](int r, int g, int b) { return g > b + 10 && g > r + 10; });
  ASSERT_TRUE(png.ok);
  EXPECT_EQ(png.width, 640);
  EXPECT_EQ(png.height, 480);
  const int coloured = png.count;
  EXPECT_GT(coloured, 10000);  // the square covers a good part of the figure
}

TEST(RegionPlotTest, SvgIsWritten) {
  const std::string path = ::testing::TempDir() + "region_plot_test.svg";
  DrawRegionPlot(Square(), path);
  std::ifstream file(path);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_GT(text.size(), 1000u);
}

// A CoM path: its feasible steps green, its infeasible ones red.
TEST(RegionPlotTest, ACoMPathIsDrawnByItsSamplesVerdicts) {
  RegionPlot plot = Square();
  plot.com.reset();
  plot.com_path.resize(2, 20);
  for (int k = 0; k < 20; ++k) {
    plot.com_path.col(k) = Eigen::Vector2d(-0.25 + 0.03 * k, 0.01 * k);
    plot.com_feasible.push_back(k < 12);
  }
  const std::string path = ::testing::TempDir() + "region_plot_path.png";
  DrawRegionPlot(plot, path);
  const auto count = [&](auto keep) { return testing::ReadPng(path, keep).count; };
  EXPECT_GT(count([](int r, int g, int b) { return r > 180 && g < 60 && b < 60; }), 150);  // red steps
  EXPECT_GT(count([](int r, int g, int b) { return g > 110 && r < 60 && b < 80; }), 150);  // green steps
  plot.com_feasible.pop_back();
  EXPECT_THROW(DrawRegionPlot(plot, path), std::invalid_argument);
}

TEST(RegionPlotTest, BadRequestsAreRejected) {
  EXPECT_THROW(DrawRegionPlot(Square(), "figure.jpg"), std::invalid_argument);
  EXPECT_THROW(DrawRegionPlot(RegionPlot{}, "empty.png"), std::invalid_argument);
  EXPECT_THROW(DrawRegionPlot(Square(), "/nonexistent/directory/figure.png"), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly

#include "actpoly/plot/force_polytope_plot.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "png_pixels.h"

namespace actpoly {
namespace {

// A box of contact forces above the ground, with a 4-sided pyramid.
ForcePolytopePlot Box() {
  ForcePolytopePlot plot;
  plot.title = "a box of forces";
  plot.vertices.resize(3, 8);
  for (int v = 0; v < 8; ++v) plot.vertices.col(v) << (v & 1 ? 100 : -100), (v & 2 ? 80 : -80), (v & 4 ? 400 : 50);
  plot.facets = {{0, 2, 4, 6}, {1, 3, 5, 7}, {0, 1, 4, 5}, {2, 3, 6, 7}, {0, 1, 2, 3}, {4, 5, 6, 7}};
  plot.cone_edges.resize(3, 4);
  plot.cone_edges << 0.6, -0.6, 0, 0, 0, 0, 0.6, -0.6, 0.8, 0.8, 0.8, 0.8;
  plot.width = 900;
  plot.height = 330;
  return plot;
}

TEST(ForcePolytopePlotTest, PngHasTheRequestedSizeAndShowsThePolytopeAndTheCone) {
  const std::string path = ::testing::TempDir() + "force_polytope_plot_test.png";
  DrawForcePolytopePlot(Box(), path);
  const testing::PngPixels facets = testing::ReadPng(path, [](int r, int g, int b) { return g > b + 10 && g > r + 10; });
  const testing::PngPixels cone = testing::ReadPng(path, [](int r, int g, int b) { return b > g + 40 && b > r + 80; });
  ASSERT_TRUE(facets.ok);
  ASSERT_EQ(facets.width, 900);
  ASSERT_EQ(facets.height, 330);
  const int green = facets.count, blue = cone.count;
  EXPECT_GT(green, 10000);
  EXPECT_GT(blue, 100);
}

TEST(ForcePolytopePlotTest, SvgIsWrittenAndBadInputIsRejected) {
  const std::string path = ::testing::TempDir() + "force_polytope_plot_test.svg";
  DrawForcePolytopePlot(Box(), path);
  std::ifstream file(path);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<svg"), std::string::npos);
  ForcePolytopePlot bad = Box();
  bad.facets.push_back({0, 9});
  EXPECT_THROW(DrawForcePolytopePlot(bad, path), std::invalid_argument);
  EXPECT_THROW(DrawForcePolytopePlot(ForcePolytopePlot{}, path), std::invalid_argument);
  EXPECT_THROW(DrawForcePolytopePlot(Box(), "forces.jpg"), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly

#include "actpoly/plot/region_plot.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>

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
  cairo_surface_t* image = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(image), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(image), 640);
  EXPECT_EQ(cairo_image_surface_get_height(image), 480);
  const unsigned char* data = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  int coloured = 0;
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      const unsigned char* p = data + y * stride + 4 * x;  // B, G, R, A
      if (p[1] > p[0] + 10 && p[1] > p[2] + 10) ++coloured;  // the green region (translucent)
    }
  }
  cairo_surface_destroy(image);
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

TEST(RegionPlotTest, BadRequestsAreRejected) {
  EXPECT_THROW(DrawRegionPlot(Square(), "figure.jpg"), std::invalid_argument);
  EXPECT_THROW(DrawRegionPlot(RegionPlot{}, "empty.png"), std::invalid_argument);
  EXPECT_THROW(DrawRegionPlot(Square(), "/nonexistent/directory/figure.png"), std::runtime_error);
}

}  // namespace
}  // namespace actpoly

#include "actpoly/plot/margin_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "png_pixels.h"

namespace actpoly {
namespace {

MarginPlot Crawl() {
  MarginPlot plot;
  plot.title = "crawl";
  for (int k = 0; k <= 20; ++k) {
    plot.t.push_back(0.05 * k);
    plot.margin.push_back(k < 7 ? 100.0 - 12.0 * k : -std::numeric_limits<double>::infinity());
  }
  plot.legs = {"LF", "RF"};
  plot.in_contact = {std::vector<bool>(21, true), std::vector<bool>(21, false)};
  for (int k = 0; k < 10; ++k) plot.in_contact[1][k] = true;
  plot.infeasible = {{{0.35, 1.0}, "LF friction face 3"}};
  plot.width = 640;
  plot.height = 400;
  return plot;
}

TEST(MarginPlotTest, TheMarginTheInfeasibleShadeAndTheGaitAreDrawn) {
  const std::string path = ::testing::TempDir() + "margin_plot_test.png";
  DrawMarginPlot(Crawl(), path);
  const auto count = [&](auto keep) { return testing::ReadPng(path, keep).count; };
  EXPECT_GT(count([](int r, int g, int b) { return b > 150 && r < 100 && g < 120; }), 100);  // the margin line
  EXPECT_GT(count([](int r, int g, int b) { return r > 230 && g < 215 && b < 215 && r - g > 30; }), 5000);  // shade
  EXPECT_GT(count([](int r, int g, int b) { return r < 80 && g < 80 && b < 80; }), 3000);  // the gait bars
  const testing::PngPixels png = testing::ReadPng(path, [](int, int, int) { return true; });
  EXPECT_EQ(png.width, 640);
  EXPECT_EQ(png.height, 400);
}

TEST(MarginPlotTest, InconsistentPlotsAreRefused) {
  MarginPlot plot = Crawl();
  plot.margin.pop_back();
  EXPECT_THROW(DrawMarginPlot(plot, ::testing::TempDir() + "bad.png"), std::invalid_argument);
  plot = Crawl();
  plot.t[3] = plot.t[2];
  EXPECT_THROW(DrawMarginPlot(plot, ::testing::TempDir() + "bad.png"), std::invalid_argument);
  EXPECT_THROW(DrawMarginPlot(Crawl(), ::testing::TempDir() + "bad.jpg"), std::invalid_argument);
}

}  // namespace
}  // namespace actpoly

#include "tools/protocols/plot.h"

#include "tests/temp_dir.h"

#include <gtest/gtest.h>

#include <fstream>

namespace eyehand::protocols {
namespace {

namespace fs = std::filesystem;

TEST(Plot, WritesAPngWithTheRequestedSize) {
  const eyehand::testing::TempDir tmp("plot");
  const fs::path out = tmp.path() / "figures" / "figure.png";
  Figure figure;
  figure.title = "test";
  figure.width_px = 320;
  figure.height_px = 200;
  Panel panel;
  panel.series.push_back({"line", {0, 1, 2}, {0, 1, 4}});
  panel.series.push_back(histogram_series("hist", {0.1, 0.2, 0.25, 0.9}, 4, 0, 1));
  figure.panels.push_back(panel);
  save_png(figure, out);
  std::ifstream in(out, std::ios::binary);
  unsigned char header[24] = {};
  in.read(reinterpret_cast<char*>(header), sizeof header);
  ASSERT_TRUE(in);
  EXPECT_EQ(header[1], 'P');
  EXPECT_EQ(header[2], 'N');
  EXPECT_EQ(header[3], 'G');
  const int width = (header[16] << 24) | (header[17] << 16) | (header[18] << 8) | header[19];
  const int height = (header[20] << 24) | (header[21] << 16) | (header[22] << 8) | header[23];
  EXPECT_EQ(width, 320);
  EXPECT_EQ(height, 200);
}

TEST(Plot, HistogramCountsEveryValueInRange) {
  const Series s = histogram_series("h", {0.0, 0.49, 0.5, 1.0, 2.0}, 2, 0.0, 1.0);
  ASSERT_EQ(s.y.size(), 2u);
  EXPECT_EQ(s.y[0], 2);
  EXPECT_EQ(s.y[1], 2);  // 1.0 falls in the last bin; 2.0 is outside
}

TEST(Plot, MismatchedSeriesIsAnError) {
  Figure figure;
  Panel panel;
  panel.series.push_back({"bad", {0, 1}, {0}});
  figure.panels.push_back(panel);
  const eyehand::testing::TempDir tmp("plot");
  EXPECT_THROW(save_png(figure, tmp.path() / "never.png"), std::invalid_argument);
  EXPECT_FALSE(fs::exists(tmp.path() / "never.png"));
}

TEST(Plot, ErrorBarsNeedOneBoundPerPoint) {
  const eyehand::testing::TempDir tmp("plot");
  Series bars{"interval", {0, 1, 2}, {0.5, 1.0, 0.2}};
  bars.y_low = {0.0, 0.5, -0.1};
  bars.y_high = {1.0, 1.5, 0.4};
  Figure figure;
  figure.panels.push_back(Panel{"p", "x", "y", {bars}});
  save_png(figure, tmp.path() / "bars.png");
  EXPECT_TRUE(fs::exists(tmp.path() / "bars.png"));
  figure.panels[0].series[0].y_high.pop_back();
  EXPECT_THROW(save_png(figure, tmp.path() / "never.png"), std::invalid_argument);
  EXPECT_FALSE(fs::exists(tmp.path() / "never.png"));
}

}  // namespace
}  // namespace eyehand::protocols

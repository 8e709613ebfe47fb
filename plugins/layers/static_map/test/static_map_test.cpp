// Unit tests of sdk/map_io.hpp and the `static_map` layer, on the 4 x 3 fixture map_4x3.pgm:
//
//   image row 0 (top):     0  254  205  255
//   image row 1:         100  128  200   50
//   image row 2 (bottom): 254 254    0  254
//
// With occupied_thresh 0.65 and free_thresh 0.196, p = 1 - gray/255 gives lethal for 0 and 50,
// free for 254 and 255, unknown for 100, 128, 200 and 205 (p = 0.19608 is not < 0.196).
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hanav/sdk/map_io.hpp"
#include "static_map_layer.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace {

namespace fs = std::filesystem;
using hanav::Costmap;
using hanav::StatusCode;
using hanav::plugins::StaticMapLayer;
namespace sdk = hanav::sdk;

const std::string kDataDir = HANAV_TEST_DATA_DIR;
constexpr std::uint8_t L = hanav::cost::kLethal;
constexpr std::uint8_t F = hanav::cost::kFree;
constexpr std::uint8_t U = hanav::cost::kUnknown;

// Grid rows bottom (row 0) to top, as the fixture must load in trinary mode.
const std::vector<std::vector<std::uint8_t>> kTrinaryRows = {
    {F, F, L, F},  // image row 2
    {U, U, U, L},  // image row 1
    {L, F, U, F},  // image row 0
};

void expect_rows(const Costmap& grid, const std::vector<std::vector<std::uint8_t>>& rows) {
  ASSERT_EQ(grid.size_y(), rows.size());
  for (unsigned my = 0; my < rows.size(); ++my) {
    ASSERT_EQ(grid.size_x(), rows[my].size());
    for (unsigned mx = 0; mx < rows[my].size(); ++mx)
      EXPECT_EQ(static_cast<int>(grid.at(mx, my)), static_cast<int>(rows[my][mx])) << "cell (" << mx << ", " << my << ")";
  }
}

// A scratch folder per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("hanav_static_map_" + std::string(info->name()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }

 private:
  fs::path path_;
};

// A map YAML for `image` (absolute) with the fixture's geometry and thresholds, plus `extra` lines.
std::string map_yaml(const std::string& image, const std::string& extra = "", const std::string& negate = "0") {
  return "image: " + image + "\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: " + negate +
         "\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
}

TEST(MapIo, LoadsFixtureWithVerticalFlipAndOrigin) {
  const sdk::MapLoadResult map = sdk::load_map(kDataDir + "/map_4x3.yaml");
  ASSERT_TRUE(map.status) << map.status.message();
  EXPECT_EQ(map.meta.width, 4u);
  EXPECT_EQ(map.meta.height, 3u);
  EXPECT_EQ(map.meta.mode, sdk::MapMode::kTrinary);
  EXPECT_DOUBLE_EQ(map.grid.resolution(), 0.5);
  EXPECT_DOUBLE_EQ(map.grid.geometry().origin_x, -1.0);
  EXPECT_DOUBLE_EQ(map.grid.geometry().origin_y, 2.0);
  // The relative image name is resolved against the YAML's folder, not the working directory.
  EXPECT_EQ(fs::path(map.meta.image_path), fs::path(kDataDir) / "map_4x3.pgm");
  expect_rows(map.grid, kTrinaryRows);
}

TEST(MapIo, WorldToMapOfKnownPoints) {
  const sdk::MapLoadResult map = sdk::load_map(kDataDir + "/map_4x3.yaml");
  ASSERT_TRUE(map.status) << map.status.message();
  int mx = -1;
  int my = -1;
  ASSERT_TRUE(map.grid.world_to_map(-0.9, 2.1, mx, my));  // just inside the lower-left corner
  EXPECT_EQ(mx, 0);
  EXPECT_EQ(my, 0);
  ASSERT_TRUE(map.grid.world_to_map(0.99, 3.49, mx, my));  // just inside the upper-right corner
  EXPECT_EQ(mx, 3);
  EXPECT_EQ(my, 2);
  EXPECT_FALSE(map.grid.world_to_map(1.0, 3.0, mx, my));  // right edge is outside
  EXPECT_FALSE(map.grid.world_to_map(0.0, 1.99, mx, my));  // below the origin
  // The top-left pixel (gray 0) is the upper-left cell of the map in the world.
  EXPECT_EQ(map.grid.cost_at(-0.75, 3.25), L);
  // The bottom-right pixel (gray 254) is free.
  EXPECT_EQ(map.grid.cost_at(0.75, 2.25), F);
  EXPECT_EQ(map.grid.cost_at(0.25, 2.25), L);  // bottom row, third pixel (gray 0)
}

TEST(MapIo, NegateSwapsDarkAndLight) {
  const TempDir dir;
  const std::string yaml = dir.write("negate.yaml", map_yaml(kDataDir + "/map_4x3.pgm", "", "1"));
  const sdk::MapLoadResult map = sdk::load_map(yaml);
  ASSERT_TRUE(map.status) << map.status.message();
  EXPECT_TRUE(map.meta.negate);
  // p = gray / 255: 254, 255, 205, 200 lethal; 0 free; 100, 128, 50 (p = 0.19608) unknown.
  expect_rows(map.grid, {{L, L, F, L}, {U, U, L, U}, {F, L, L, L}});
}

TEST(MapIo, NegateAcceptsBooleans) {
  const TempDir dir;
  const std::string yaml = dir.write("negate.yaml", map_yaml(kDataDir + "/map_4x3.pgm", "", "true"));
  const sdk::MapLoadResult map = sdk::load_map(yaml);
  ASSERT_TRUE(map.status) << map.status.message();
  EXPECT_TRUE(map.meta.negate);
}

TEST(MapIo, AsciiPgmEqualsBinary) {
  const TempDir dir;
  const std::string yaml = dir.write("ascii.yaml", map_yaml(kDataDir + "/map_4x3_ascii.pgm"));
  const sdk::MapLoadResult map = sdk::load_map(yaml);
  ASSERT_TRUE(map.status) << map.status.message();
  expect_rows(map.grid, kTrinaryRows);
}

TEST(MapIo, ScaleModeMapsBetweenThresholdsOntoNonObstacleCosts) {
  const TempDir dir;
  const std::string yaml = dir.write("scale.yaml", map_yaml(kDataDir + "/map_4x3.pgm", "mode: scale\n"));
  const sdk::MapLoadResult map = sdk::load_map(yaml);
  ASSERT_TRUE(map.status) << map.status.message();
  // round((p - 0.196) / (0.65 - 0.196) * 252): gray 100 -> 229, 128 -> 168, 200 -> 11, 205 -> 0.
  expect_rows(map.grid, {{F, F, L, F}, {229, 168, 11, L}, {L, F, 0, F}});
}

TEST(MapIo, RawModeKeepsPixelValuesAsCosts) {
  const TempDir dir;
  const std::string yaml = dir.write("raw.yaml", map_yaml(kDataDir + "/map_4x3.pgm", "mode: raw\n", "1"));
  const sdk::MapLoadResult map = sdk::load_map(yaml);
  ASSERT_TRUE(map.status) << map.status.message();
  // negate is ignored in raw mode.
  expect_rows(map.grid, {{254, 254, 0, 254}, {100, 128, 200, 50}, {0, 254, 205, 255}});
}

TEST(MapIo, ThresholdsAreStrictAsInNav2) {
  // maxval 2: gray 1 gives p = 0.5 exactly; with both thresholds at 0.5 that is neither
  // "occupied_thresh < p" nor "p < free_thresh" (nav2_map_server map_io.cpp), so unknown.
  const TempDir dir;
  const std::string pgm = dir.write("half.pgm", "P2\n3 1\n2\n0 1 2\n");
  const std::string yaml = dir.write(
      "half.yaml", "image: half.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                   "occupied_thresh: 0.5\nfree_thresh: 0.4999\n");
  const sdk::MapLoadResult map = sdk::load_map(yaml);
  ASSERT_TRUE(map.status) << map.status.message();
  expect_rows(map.grid, {{L, U, F}});
}

TEST(MapIo, BrokenHeaderNamesFileAndField) {
  const TempDir dir;
  const std::string image = kDataDir + "/broken_header.pgm";
  const sdk::MapLoadResult map = sdk::load_map(dir.write("m.yaml", map_yaml(image)));
  ASSERT_FALSE(map.status);
  EXPECT_EQ(map.status.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(map.status.message(), image + ": bad PGM header: expected height, found 'x'");
  EXPECT_EQ(map.grid.size_x(), 0u);
}

TEST(MapIo, TruncatedDataSaysHowMuchIsMissing) {
  const TempDir dir;
  const std::string image = kDataDir + "/truncated.pgm";
  const sdk::MapLoadResult map = sdk::load_map(dir.write("m.yaml", map_yaml(image)));
  ASSERT_FALSE(map.status);
  EXPECT_EQ(map.status.message(), image + ": truncated pixel data: expected 4 x 3 = 12 bytes, found 7");
}

TEST(MapIo, TruncatedAsciiData) {
  const TempDir dir;
  const std::string image = dir.write("short.pgm", "P2\n4 3\n255\n1 2 3 4 5\n");
  const sdk::MapLoadResult map = sdk::load_map(dir.write("m.yaml", map_yaml(image)));
  ASSERT_FALSE(map.status);
  EXPECT_EQ(map.status.message(), image + ": truncated pixel data: expected 12 values, found 5");
}

TEST(MapIo, WrongMagicIsRejected) {
  const TempDir dir;
  const std::string image = kDataDir + "/wrong_magic.pgm";
  const sdk::MapLoadResult map = sdk::load_map(dir.write("m.yaml", map_yaml(image)));
  ASSERT_FALSE(map.status);
  EXPECT_EQ(map.status.message(),
            image + ": not a PGM image: expected magic 'P5' (binary) or 'P2' (ASCII), found 'P6'");
}

TEST(MapIo, SixteenBitPgmIsRejected) {
  const TempDir dir;
  const std::string image = dir.write("deep.pgm", "P2\n1 1\n65535\n7\n");
  const sdk::MapLoadResult map = sdk::load_map(dir.write("m.yaml", map_yaml(image)));
  ASSERT_FALSE(map.status);
  EXPECT_NE(map.status.message().find(image + ": 16-bit PGM (maxval 65535) is not supported"), std::string::npos)
      << map.status.message();
}

TEST(MapIo, MissingImageIsNotFoundAndNamesTheImage) {
  const TempDir dir;
  const std::string yaml = dir.write("m.yaml", map_yaml("nowhere.pgm"));
  const sdk::MapLoadResult map = sdk::load_map(yaml);
  ASSERT_FALSE(map.status);
  EXPECT_EQ(map.status.code(), StatusCode::kNotFound);
  const std::string expected_image = (fs::path(yaml).parent_path() / "nowhere.pgm").string();
  EXPECT_EQ(map.status.message().rfind(expected_image + ": cannot open image file", 0), 0u) << map.status.message();
}

TEST(MapIo, MissingYamlIsNotFound) {
  const sdk::MapLoadResult map = sdk::load_map("/nonexistent/dir/map.yaml");
  ASSERT_FALSE(map.status);
  EXPECT_EQ(map.status.code(), StatusCode::kNotFound);
  EXPECT_EQ(map.status.message().rfind("/nonexistent/dir/map.yaml: cannot open map file", 0), 0u);
}

TEST(MapIo, YamlKeyProblemsAreAllReportedWithLineAndColumn) {
  const TempDir dir;
  const std::string yaml = dir.write("bad.yaml",
                                     "image: map.pgm\n"
                                     "resolution: 0.05\n"
                                     "origin: [1.0, 2.0]\n"
                                     "negat: 1\n"
                                     "occupied_thresh: 0.65\n"
                                     "free_thresh: 0.196\n"
                                     "mode: fancy\n");
  const sdk::MapLoadResult map = sdk::load_map(yaml);
  ASSERT_FALSE(map.status);
  EXPECT_EQ(map.status.code(), StatusCode::kInvalidArgument);
  const std::string& m = map.status.message();
  EXPECT_NE(m.find(yaml + ":3:9: expected a list of exactly 3 numbers [x, y, yaw] (got 2 elements) (key 'origin')"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find(yaml + ":4:1: unknown key;"), std::string::npos) << m;
  EXPECT_NE(m.find("(key 'negat')"), std::string::npos) << m;
  EXPECT_NE(m.find(yaml + ":7:7: expected one of trinary, scale, raw (key 'mode')"), std::string::npos) << m;
  EXPECT_NE(m.find(yaml + ":1:1: required key is missing (key 'negate')"), std::string::npos) << m;
}

TEST(MapIo, ValueRangesAreChecked) {
  const TempDir dir;
  const std::string yaml = dir.write("bad.yaml",
                                     "image: map.pgm\n"
                                     "resolution: -0.05\n"
                                     "origin: [0, 0, 0]\n"
                                     "negate: 2\n"
                                     "occupied_thresh: 0.3\n"
                                     "free_thresh: 0.5\n");
  const sdk::MapLoadResult map = sdk::load_map(yaml);
  ASSERT_FALSE(map.status);
  const std::string& m = map.status.message();
  EXPECT_NE(m.find(yaml + ":2:13: expected a number > 0 (m per pixel) (key 'resolution')"), std::string::npos) << m;
  EXPECT_NE(m.find(yaml + ":4:9: expected 0 or 1 (key 'negate')"), std::string::npos) << m;
  EXPECT_NE(m.find(yaml + ":6:14: must be smaller than occupied_thresh"), std::string::npos) << m;
}

TEST(MapIo, YamlSyntaxErrorHasLocation) {
  const TempDir dir;
  const std::string yaml = dir.write("syntax.yaml", "image: a.pgm\norigin: [0, 0\n");
  const sdk::MapLoadResult map = sdk::load_map(yaml);
  ASSERT_FALSE(map.status);
  EXPECT_EQ(map.status.message().rfind(yaml + ":", 0), 0u) << map.status.message();
  EXPECT_NE(map.status.message().find("YAML syntax error"), std::string::npos) << map.status.message();
}

// --- the layer ---

hanav::Params layer_params(const std::string& yaml, bool use_unknown = true) {
  return hanav::testing::params_from_schema(StaticMapLayer::schema(), {{"map", yaml}, {"use_unknown", use_unknown}});
}

TEST(StaticMapLayer, ConfigureErrorNamesTheFile) {
  StaticMapLayer layer;
  hanav::testing::FakeHost host;
  const hanav::Status s = layer.configure(layer_params("/nonexistent/map.yaml"), host);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.message().rfind("/nonexistent/map.yaml: ", 0), 0u) << s.message();
  EXPECT_FALSE(layer.preferred_geometry().has_value());
}

TEST(StaticMapLayer, PrefersTheMapGeometry) {
  StaticMapLayer layer;
  hanav::testing::FakeHost host;
  ASSERT_TRUE(layer.configure(layer_params(kDataDir + "/map_4x3.yaml"), host));
  const auto geometry = layer.preferred_geometry();
  ASSERT_TRUE(geometry.has_value());
  EXPECT_EQ(geometry->size_x, 4u);
  EXPECT_EQ(geometry->size_y, 3u);
  EXPECT_DOUBLE_EQ(geometry->resolution, 0.5);
  EXPECT_DOUBLE_EQ(geometry->origin_x, -1.0);
  EXPECT_DOUBLE_EQ(geometry->origin_y, 2.0);
}

TEST(StaticMapLayer, BoundsCoverTheWholeMapOnTheFirstUpdateOnly) {
  StaticMapLayer layer;
  hanav::testing::FakeHost host;
  ASSERT_TRUE(layer.configure(layer_params(kDataDir + "/map_4x3.yaml"), host));
  const hanav::GridGeometry geometry = *layer.preferred_geometry();
  ASSERT_TRUE(layer.on_geometry(geometry));
  const Costmap master(geometry);

  hanav::LayerContext context;
  context.first_update = true;
  hanav::WorldBounds bounds;
  layer.update_bounds(context, bounds);
  ASSERT_FALSE(bounds.empty());
  const hanav::CellBounds cells = master.to_cells(bounds);
  EXPECT_EQ(cells.min_x, 0);
  EXPECT_EQ(cells.min_y, 0);
  EXPECT_EQ(cells.max_x, 4);
  EXPECT_EQ(cells.max_y, 3);

  context.first_update = false;  // the static map does not change afterwards
  hanav::WorldBounds later;
  layer.update_bounds(context, later);
  EXPECT_TRUE(later.empty());
}

TEST(StaticMapLayer, OverwritesExactlyTheWindow) {
  StaticMapLayer layer;
  hanav::testing::FakeHost host;
  ASSERT_TRUE(layer.configure(layer_params(kDataDir + "/map_4x3.yaml"), host));
  const hanav::GridGeometry geometry = *layer.preferred_geometry();
  ASSERT_TRUE(layer.on_geometry(geometry));
  Costmap master(geometry, 77);
  const hanav::LayerContext context;
  layer.update_costs(context, master, hanav::CellBounds{1, 0, 3, 2});
  for (unsigned my = 0; my < 3; ++my) {
    for (unsigned mx = 0; mx < 4; ++mx) {
      const bool inside = mx >= 1 && mx < 3 && my < 2;
      // True overwrite: unknown map cells replace what the master had.
      EXPECT_EQ(master.at(mx, my), inside ? kTrinaryRows[my][mx] : 77) << "cell (" << mx << ", " << my << ")";
    }
  }
  layer.update_costs(context, master, master.full_bounds());
  expect_rows(master, kTrinaryRows);
}

TEST(StaticMapLayer, UseUnknownFalseMakesUnknownFree) {
  StaticMapLayer layer;
  hanav::testing::FakeHost host;
  ASSERT_TRUE(layer.configure(layer_params(kDataDir + "/map_4x3.yaml", false), host));
  const hanav::GridGeometry geometry = *layer.preferred_geometry();
  ASSERT_TRUE(layer.on_geometry(geometry));
  Costmap master(geometry, 77);
  layer.update_costs(hanav::LayerContext{}, master, master.full_bounds());
  expect_rows(master, {{F, F, L, F}, {F, F, F, L}, {L, F, F, F}});
}

TEST(StaticMapLayer, ShiftedLargerGeometryCopiesByWorldCoordinates) {
  StaticMapLayer layer;
  hanav::testing::FakeHost host;
  ASSERT_TRUE(layer.configure(layer_params(kDataDir + "/map_4x3.yaml"), host));
  // Same resolution, one cell further left and down, two cells larger each way.
  hanav::GridGeometry geometry;
  geometry.size_x = 6;
  geometry.size_y = 5;
  geometry.resolution = 0.5;
  geometry.origin_x = -1.5;
  geometry.origin_y = 1.5;
  ASSERT_TRUE(layer.on_geometry(geometry));
  Costmap master(geometry, 77);
  layer.update_costs(hanav::LayerContext{}, master, master.full_bounds());
  for (unsigned my = 0; my < 5; ++my) {
    for (unsigned mx = 0; mx < 6; ++mx) {
      const bool in_map = mx >= 1 && mx <= 4 && my >= 1 && my <= 3;
      const std::uint8_t expected = in_map ? kTrinaryRows[my - 1][mx - 1] : U;
      EXPECT_EQ(master.at(mx, my), expected) << "cell (" << mx << ", " << my << ")";
    }
  }
}

TEST(StaticMapLayer, CoarserGeometryKeepsTheHighestKnownCost) {
  StaticMapLayer layer;
  hanav::testing::FakeHost host;
  ASSERT_TRUE(layer.configure(layer_params(kDataDir + "/map_4x3.yaml"), host));
  // 1 m cells over the lower 2 x 2 blocks of the map: block (0,0) covers map cells x 0..1, y 0..1.
  hanav::GridGeometry geometry;
  geometry.size_x = 2;
  geometry.size_y = 1;
  geometry.resolution = 1.0;
  geometry.origin_x = -1.0;
  geometry.origin_y = 2.0;
  ASSERT_TRUE(layer.on_geometry(geometry));
  Costmap master(geometry, 77);
  layer.update_costs(hanav::LayerContext{}, master, master.full_bounds());
  EXPECT_EQ(master.at(0, 0), F);  // {F, F, U, U}: highest known is free, not unknown
  EXPECT_EQ(master.at(1, 0), L);  // {L, F, U, L}: a lethal cell is never lost
}

TEST(StaticMapLayer, OnGeometryBeforeConfigureFails) {
  StaticMapLayer layer;
  EXPECT_EQ(layer.on_geometry(hanav::GridGeometry{}).code(), StatusCode::kFailedPrecondition);
}

}  // namespace

// The costmap node: geometry from the first layer that has one, Nav2's two passes in list order,
// rolling windows that follow the robot.
#include <gtest/gtest.h>

#include <vector>

#include "framework/costmap/layered_costmap.hpp"

namespace hf = hanav::framework;

namespace {

// Records the calls it receives into a shared log, writes `value` at one world point.
class ProbeLayer final : public hanav::Layer {
 public:
  ProbeLayer(std::vector<std::string>* calls, std::string name, hanav::Point2D at, std::uint8_t value,
             std::optional<hanav::GridGeometry> geometry = std::nullopt)
      : calls_(calls), name_(std::move(name)), at_(at), value_(value), geometry_(geometry) {}
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  std::optional<hanav::GridGeometry> preferred_geometry() const override { return geometry_; }
  hanav::Status on_geometry(const hanav::GridGeometry& g) override {
    seen_ = g;
    return {};
  }
  void update_bounds(const hanav::LayerContext& ctx, hanav::WorldBounds& bounds) override {
    calls_->push_back(name_ + ".bounds" + (ctx.first_update ? "(first)" : ""));
    bounds.include(at_.x, at_.y);
  }
  void update_costs(const hanav::LayerContext&, hanav::Costmap& master, const hanav::CellBounds& window) override {
    calls_->push_back(name_ + ".costs");
    int mx = 0, my = 0;
    if (master.world_to_map(at_.x, at_.y, mx, my) && mx >= window.min_x && mx < window.max_x && my >= window.min_y &&
        my < window.max_y) {
      master.set(static_cast<unsigned>(mx), static_cast<unsigned>(my), std::max(master.at(mx, my), value_));
    }
  }
  hanav::GridGeometry seen_;

 private:
  std::vector<std::string>* calls_;
  std::string name_;
  hanav::Point2D at_;
  std::uint8_t value_;
  std::optional<hanav::GridGeometry> geometry_;
};

}  // namespace

TEST(LayeredCostmap, TwoPassesInListOrderAndGeometryFromTheFirstLayerThatHasOne) {
  std::vector<std::string> calls;
  const hanav::GridGeometry map_geometry{20, 10, 0.5, -5.0, -2.0};
  std::vector<hf::LayeredCostmap::NamedLayer> layers;
  layers.push_back({"a", hf::PluginPtr<hanav::Layer>(new ProbeLayer(&calls, "a", {1.0, 1.0}, 100))});
  layers.push_back({"b", hf::PluginPtr<hanav::Layer>(new ProbeLayer(&calls, "b", {2.0, 1.0}, 254, map_geometry))});
  auto* b = static_cast<ProbeLayer*>(layers[1].layer.get());
  hf::LayeredCostmap costmap(hf::CostmapSettings{}, std::move(layers));
  hanav::WorldSnapshot world;
  ASSERT_TRUE(costmap.update(world));
  EXPECT_EQ(costmap.costmap().geometry(), map_geometry);
  EXPECT_EQ(b->seen_, map_geometry);
  EXPECT_EQ(calls, (std::vector<std::string>{"a.bounds(first)", "b.bounds(first)", "a.costs", "b.costs"}));
  EXPECT_EQ(costmap.costmap().cost_at(1.0, 1.0), 100);
  EXPECT_EQ(costmap.costmap().cost_at(2.0, 1.0), 254);
  EXPECT_EQ(costmap.costmap().cost_at(0.0, 0.0), 0);
  ASSERT_TRUE(costmap.update(world));
  EXPECT_EQ(calls[4], "a.bounds");  // first_update only once
}

TEST(LayeredCostmap, RollingWindowFollowsTheRobot) {
  std::vector<std::string> calls;
  std::vector<hf::LayeredCostmap::NamedLayer> layers;
  layers.push_back({"a", hf::PluginPtr<hanav::Layer>(new ProbeLayer(&calls, "a", {10.0, 10.0}, 200))});
  hf::CostmapSettings settings;
  settings.rolling_window = true;
  settings.width = 4.0;
  settings.height = 4.0;
  settings.resolution = 0.1;
  hf::LayeredCostmap costmap(settings, std::move(layers));
  hanav::WorldSnapshot world;
  ASSERT_TRUE(costmap.update(world));
  EXPECT_EQ(costmap.costmap().size_x(), 40u);
  EXPECT_NEAR(costmap.costmap().geometry().origin_x, -2.0, 1e-9);
  EXPECT_EQ(costmap.costmap().cost_at(10.0, 10.0), hanav::cost::kUnknown);  // outside the window
  world.robot.pose = {9.0, 9.5, 0.0};
  ASSERT_TRUE(costmap.update(world));
  EXPECT_NEAR(costmap.costmap().geometry().origin_x, 7.0, 1e-9);
  EXPECT_NEAR(costmap.costmap().geometry().origin_y, 7.5, 1e-9);
  EXPECT_EQ(costmap.costmap().cost_at(10.0, 10.0), 200);
}

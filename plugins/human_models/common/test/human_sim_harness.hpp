// Test helper: a tiny simulator for human_model unit tests, stepping models as framework/sim does.
//
//   HumanSim sim(open_map(20, 10));
//   sim.add<SocialForceModel>(agent, {{"social_weight", 2.1}}, /*seed=*/1);
//   sim.run(10.0);                       // 0.05 s steps; sim.tracks[i] is human i now
//
// Contract it reproduces (ARCHITECTURE.md §9, framework/sim/humans.cpp): configure -> reset(agent,
// seed) at time 0; each step every model sees the previous step's states of all humans (itself
// included), `world.time` is the time at the start of the step. Models are stepped from
// agent.start_time on. Only <hanav/...> headers and GoogleTest.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <initializer_list>
#include <memory>
#include <utility>
#include <vector>

#include "hanav/costmap.hpp"
#include "hanav/human_model.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace hanav::testing {

// A free map of width x height metres at 0.05 m, origin (0, 0).
inline Costmap open_map(double width_m, double height_m, double resolution = 0.05) {
  GridGeometry g;
  g.size_x = static_cast<unsigned>(width_m / resolution + 0.5);
  g.size_y = static_cast<unsigned>(height_m / resolution + 0.5);
  g.resolution = resolution;
  return Costmap(g, cost::kFree);
}

// Marks the world rectangle [x0, x1] x [y0, y1] lethal.
inline void add_wall(Costmap& map, double x0, double y0, double x1, double y1) {
  for (unsigned my = 0; my < map.size_y(); ++my)
    for (unsigned mx = 0; mx < map.size_x(); ++mx) {
      const Point2D c = map.map_to_world(static_cast<int>(mx), static_cast<int>(my));
      if (c.x >= x0 && c.x <= x1 && c.y >= y0 && c.y <= y1) map.set(mx, my, cost::kLethal);
    }
}

inline HumanAgent walker(int id, Pose2D start, Point2D goal, double speed = 1.2) {
  HumanAgent a;
  a.id = id;
  a.start = start;
  a.goal = Pose2D{goal.x, goal.y, 0.0};
  a.speed = speed;
  return a;
}

class HumanSim {
 public:
  explicit HumanSim(Costmap map) : map_(std::move(map)) {
    robot.pose = {1000.0, 1000.0, 0.0};  // out of the way unless a test places it
  }

  // Adds a human driven by model `T` configured from its schema plus `overrides`.
  template <class T>
  T& add(const HumanAgent& agent, std::initializer_list<ParamOverride> overrides = {}, std::uint64_t seed = 1) {
    auto model = std::make_unique<T>();
    T& ref = *model;
    const Status configured = model->configure(params_from_schema(T::schema(), overrides), host_);
    EXPECT_TRUE(configured) << configured.message();
    const Status reset = model->reset(agent, seed);
    EXPECT_TRUE(reset) << reset.message();
    HumanTrack track;
    track.id = agent.id;
    track.pose = agent.start;
    track.radius = agent.radius;
    models_.push_back(std::move(model));
    agents_.push_back(agent);
    tracks.push_back(track);
    return ref;
  }

  // One step of every present human. False if a model reported a failure.
  bool step() {
    present_.clear();
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < tracks.size(); ++i)
      if (time + 1e-9 >= agents_[i].start_time) {
        present_.push_back(tracks[i]);
        index.push_back(i);
      }
    HumanWorldView view;
    view.time = time;
    view.map = &map_;
    view.humans = present_;
    view.robot = robot;
    view.robot_radius = robot_radius;
    view.planner = planner;
    for (const std::size_t i : index)
      if (!models_[i]->step(view, dt, tracks[i])) return false;
    time += dt;
    if (on_step) on_step(*this);
    return true;
  }
  // Steps until `until` seconds of simulated time (or a failure).
  bool run(double until) {
    while (time + 1e-9 < until)
      if (!step()) return false;
    return true;
  }

  [[nodiscard]] const Costmap& map() const { return map_; }
  [[nodiscard]] HumanModel& model(std::size_t i) { return *models_[i]; }

  std::vector<HumanTrack> tracks;
  RobotState robot;
  double robot_radius = 0.3;
  GlobalPlanner* planner = nullptr;
  double time = 0.0;
  double dt = 0.05;
  std::function<void(HumanSim&)> on_step;  // called after every step (measurements, moving the robot)

 private:
  Costmap map_;
  FakeHost host_;
  std::vector<std::unique_ptr<HumanModel>> models_;
  std::vector<HumanAgent> agents_;
  std::vector<HumanTrack> present_;
};

}  // namespace hanav::testing

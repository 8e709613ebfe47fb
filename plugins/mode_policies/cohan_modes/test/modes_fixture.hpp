// A hand-built world for the `cohan_modes` tests: the robot at the origin facing +x, a goal 8 m
// ahead, a 10 m x 10 m local costmap (0.05 m cells, origin (−5, −5)) and humans that a fake tracker
// reports every cycle (stamp = world time) and that walk at their velocity between cycles.
// `step()` runs one 0.1 s cycle: world.time = 0.1 · cycle.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "cohan_modes_policy.hpp"
#include "testing/fake_host.hpp"
#include "testing/params_from_schema.hpp"

namespace cohan_modes_test {

using hanav::HumanState;
using hanav::PlanningMode;
using hanav::plugins::CohanModesPolicy;

inline constexpr double kDt = 0.1;

struct Scene {
  explicit Scene(std::initializer_list<hanav::testing::ParamOverride> overrides = {}) {
    host.robot_limits.footprint_radius = 0.34;
    status = policy.configure(hanav::testing::params_from_schema(CohanModesPolicy::schema(), overrides), host);
    EXPECT_TRUE(status) << status.message();
    world.goal = hanav::Pose2D{8.0, 0.0, 0.0};
  }

  // Adds human `id` or moves it to (x, y) with velocity (vx, vy).
  hanav::HumanTrack& human(int id, double x, double y, double vx = 0.0, double vy = 0.0) {
    hanav::HumanTrack* h = find(id);
    if (h == nullptr) h = &world.humans.emplace_back();
    h->id = id;
    h->pose = {x, y, 0.0};
    h->velocity = {vx, vy, 0.0};
    return *h;
  }
  void walk(int id, double vx, double vy) {
    hanav::HumanTrack* h = find(id);
    ASSERT_NE(h, nullptr);
    h->velocity = {vx, vy, 0.0};
  }
  void remove(int id) {
    for (auto it = world.humans.begin(); it != world.humans.end(); ++it)
      if (it->id == id) {
        world.humans.erase(it);
        return;
      }
  }
  hanav::HumanTrack* find(int id) {
    for (hanav::HumanTrack& h : world.humans)
      if (h.id == id) return &h;
    return nullptr;
  }
  // Lethal cells over the world rectangle [x0, x1] x [y0, y1].
  void wall(double x0, double x1, double y0, double y1) {
    for (double y = y0; y <= y1 + 1e-9; y += 0.025)
      for (double x = x0; x <= x1 + 1e-9; x += 0.025) {
        int mx = 0;
        int my = 0;
        if (map.world_to_map(x, y, mx, my))
          map.set(static_cast<unsigned>(mx), static_cast<unsigned>(my), hanav::cost::kLethal);
      }
  }

  // One cycle: the tracker stamps its humans, the policy assesses, the humans walk on.
  hanav::Status step() {
    world.time = kDt * cycle;
    for (hanav::HumanTrack& h : world.humans) h.stamp = world.time;
    input.world = &world;
    input.costmap = use_map ? &map : nullptr;
    status = policy.assess(input, decision);
    for (hanav::HumanTrack& h : world.humans) {
      h.pose.x += kDt * h.velocity.vx;
      h.pose.y += kDt * h.velocity.vy;
    }
    ++cycle;
    return status;
  }
  void steps(int n) {
    for (int k = 0; k < n; ++k) step();
  }
  // Cycles until the mode is `mode` (at most `limit`); returns how many were run.
  int run_until(PlanningMode mode, int limit) {
    for (int k = 1; k <= limit; ++k) {
      step();
      if (decision.mode == mode) return k;
    }
    return -1;
  }

  // Cycles while the mode is `mode` (at most `limit`); returns how many were run until it changed.
  int run_while(PlanningMode mode, int limit) {
    for (int k = 1; k <= limit; ++k) {
      step();
      if (decision.mode != mode) return k;
    }
    return -1;
  }

  [[nodiscard]] const hanav::HumanAssessment* assessment(int id) const {
    for (const hanav::HumanAssessment& a : decision.humans)
      if (a.human_id == id) return &a;
    return nullptr;
  }
  [[nodiscard]] HumanState state(int id) const {
    const hanav::HumanAssessment* a = assessment(id);
    return a != nullptr ? a->state : HumanState::kUnknown;
  }
  [[nodiscard]] bool banded(int id) const {
    for (int b : decision.banded_humans)
      if (b == id) return true;
    return false;
  }
  [[nodiscard]] std::string predictor(int id) const {
    for (const hanav::PredictorAssignment& p : decision.predictors)
      if (p.human_id == id) return p.predictor;
    return "";
  }
  [[nodiscard]] bool reason_has(const std::string& fragment) const {
    return decision.reason.find(fragment) != std::string::npos;
  }

  // Human 1 walks from (1.0, 0.5) to (1.0, 0.0) in front of the robot at 0.5 m/s (cycles 0–9),
  // then stands there, 1 m ahead. Runs those 10 cycles.
  void human_stops_in_front(int id = 1) {
    human(id, 1.0, 0.5, 0.0, -0.5);
    steps(10);
    walk(id, 0.0, 0.0);
  }

  hanav::testing::FakeHost host;
  CohanModesPolicy policy;
  hanav::Status status;
  hanav::Costmap map{hanav::GridGeometry{200, 200, 0.05, -5.0, -5.0}};
  bool use_map = true;
  hanav::WorldSnapshot world;
  hanav::ModeInput input;
  hanav::ModeDecision decision;
  int cycle = 0;
};

}  // namespace cohan_modes_test

// Simulator parts: swept contact checks, line of sight, simulated perception.
#include <gtest/gtest.h>

#include "framework/sim/contacts.hpp"
#include "framework/sim/perception.hpp"

namespace hanav::framework::sim {
namespace {

// 10 m x 4 m at 0.05 m, free, with a one-cell wall at x = 5 m from y = 0 to y = 3 m.
Costmap wall_map() {
  Costmap map(GridGeometry{200, 80, 0.05, 0.0, 0.0});
  for (unsigned y = 0; y < 60; ++y) map.set(100, y, cost::kLethal);
  return map;
}

TEST(Contacts, SweptDistanceCatchesDiscsThatPassThroughEachOther) {
  // Both ends 2 m apart, but the discs cross in the middle of the step.
  EXPECT_NEAR(min_distance_swept({0, 0}, {2, 0}, {2, 0}, {0, 0}), 0.0, 1e-12);
  // Parallel motion keeps the distance.
  EXPECT_NEAR(min_distance_swept({0, 0}, {1, 0}, {0, 1}, {1, 1}), 1.0, 1e-12);
  // No motion: plain distance.
  EXPECT_NEAR(min_distance_swept({0, 0}, {0, 0}, {3, 4}, {3, 4}), 5.0, 1e-12);
}

TEST(Contacts, SweptMapCheckFindsAThinWallBetweenTwoFreePoses) {
  const Costmap map = wall_map();
  EXPECT_FALSE(disc_hits_map(map, {4.0, 1.0}, {4.3, 1.0}, 0.3));
  EXPECT_TRUE(disc_hits_map(map, {4.5, 1.0}, {5.6, 1.0}, 0.3));  // both ends clear of the wall
  EXPECT_FALSE(disc_hits_map(map, {4.5, 3.5}, {5.6, 3.5}, 0.3));  // above the wall's end
}

TEST(Contacts, OneEventPerContactNotPerStep) {
  const Costmap map = wall_map();
  ContactTracker tracker(0.3);
  std::vector<ContactEvent> events;
  HumanTrack h;
  h.id = 7;
  h.radius = 0.3;
  h.pose = {2.0, 1.0, 0.0};
  std::vector<HumanTrack> humans{h};
  // Robot at 1.0 -> 1.5 -> 1.6 -> 1.6 (in contact for three steps), then away, then back.
  tracker.step(0.1, map, {1.0, 1.0}, {1.5, 1.0}, humans, humans, events);
  tracker.step(0.2, map, {1.5, 1.0}, {1.6, 1.0}, humans, humans, events);
  tracker.step(0.3, map, {1.6, 1.0}, {1.6, 1.0}, humans, humans, events);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].object, 7);
  EXPECT_DOUBLE_EQ(events[0].t, 0.1);
  tracker.step(0.4, map, {1.6, 1.0}, {0.5, 1.0}, humans, humans, events);  // ends at 1.5 m: the sweep starts in contact
  tracker.step(0.5, map, {0.5, 1.0}, {0.5, 1.0}, humans, humans, events);  // apart
  tracker.step(0.6, map, {0.5, 1.0}, {1.5, 1.0}, humans, humans, events);  // touches again
  ASSERT_EQ(events.size(), 2u);
  EXPECT_DOUBLE_EQ(events[1].t, 0.6);
  tracker.step(0.7, map, {4.5, 1.0}, {5.6, 1.0}, {}, {}, events);  // the wall
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[2].object, 0);
}

TEST(Perception, WallsHideHumansAndTheFieldOfViewIsCentredOnTheHeading) {
  const Costmap map = wall_map();
  EXPECT_FALSE(line_of_sight(map, {4.0, 1.0}, {6.0, 1.0}));
  EXPECT_TRUE(line_of_sight(map, {4.0, 3.5}, {6.0, 3.5}));
  EXPECT_TRUE(line_of_sight(map, {1.0, 1.0}, {4.0, 2.0}));

  scenario::Perception settings;
  settings.field_of_view = 3.14159;  // front half
  settings.range = 5.0;
  Perception perception(settings, 1);
  std::vector<HumanTrack> truth(4);
  truth[0].id = 1, truth[0].pose = {3.0, 1.0, 0.0};   // ahead, visible
  truth[1].id = 2, truth[1].pose = {0.5, 1.0, 0.0};   // behind
  truth[2].id = 3, truth[2].pose = {6.0, 1.0, 0.0};   // behind the wall
  truth[3].id = 4, truth[3].pose = {1.5, 0.2, 0.0};   // ahead and to the right, visible
  truth[0].velocity.vx = 1.0;
  std::vector<HumanTrack> seen;
  ASSERT_TRUE(perception.due(0.0));
  perception.observe(0.0, {1.0, 1.0, 0.0}, map, truth, seen);
  std::vector<int> ids;
  for (const HumanTrack& h : seen) ids.push_back(h.id);
  EXPECT_EQ(ids, (std::vector<int>{1, 4}));
  // The tracker reports poses and velocities; CoHAN's states are the mode policy's assessment.
  EXPECT_EQ(seen[0].state, HumanState::kUnknown);
  EXPECT_EQ(seen[1].state, HumanState::kUnknown);
  EXPECT_DOUBLE_EQ(seen[0].velocity.vx, 1.0);
  EXPECT_FALSE(perception.due(0.05));  // 10 Hz tracker
  EXPECT_TRUE(perception.due(0.1));
  settings.range = 0.5;
  Perception short_range(settings, 1);
  short_range.observe(0.0, {1.0, 1.0, 0.0}, map, truth, seen);
  EXPECT_TRUE(seen.empty());
}

TEST(Perception, NoiseIsTheSameForTheSameSeed) {
  const Costmap map = wall_map();
  scenario::Perception settings;
  settings.position_noise = 0.1;
  std::vector<HumanTrack> truth(1);
  truth[0].id = 1, truth[0].pose = {3.0, 1.0, 0.0};
  std::vector<HumanTrack> a, b, c;
  Perception p1(settings, 42), p2(settings, 42), p3(settings, 43);
  p1.observe(0.0, {1.0, 1.0, 0.0}, map, truth, a);
  p2.observe(0.0, {1.0, 1.0, 0.0}, map, truth, b);
  p3.observe(0.0, {1.0, 1.0, 0.0}, map, truth, c);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].pose.x, b[0].pose.x);
  EXPECT_NE(a[0].pose.x, c[0].pose.x);
  EXPECT_NE(a[0].pose.x, 3.0);
}

}  // namespace
}  // namespace hanav::framework::sim

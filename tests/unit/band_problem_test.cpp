// BandProblem with human bands (issue #8): variables ordered by time slice so that joint windows
// stay narrow, robot-and-human and human-pair windows bound at the same indices up to the shorter
// band, ascending columns within every Jacobian row, free human goals, the TermInput a window sees,
// and the block view agreeing with the flat view.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "framework/optim/band_problem.hpp"

namespace opt = hanav::framework::optim;
using hanav::Knot;
using hanav::TermBands;
using hanav::TermPlacement;

namespace {

// r = (a.x - b.x, a.y - b.y) for the first knot of the first two bands a window reads (robot and
// human, or human and human2), plus the ids and sizes it was given (as residuals, to check them).
class PairTerm final : public hanav::Term {
 public:
  explicit PairTerm(TermBands bands, int window = 1) : bands_(bands), window_(window) {}
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::TermSignature signature() const override {
    return {bands_, window_, 2, TermPlacement::kEveryWindow, false};
  }
  bool evaluate(const hanav::TermInput& in, std::span<double> r, double* /*jacobian*/) const override {
    const Knot& a = bands_ == TermBands::kHumanPair ? in.human[0] : in.robot[0];
    const Knot& b = bands_ == TermBands::kHumanPair ? in.human2[0] : in.human[0];
    r[0] = a.x - b.x;
    r[1] = a.y - b.y;
    seen.push_back(in);
    return true;
  }
  mutable std::vector<hanav::TermInput> seen;  // cold test use only

 private:
  TermBands bands_;
  int window_;
};

// r = (x - target_x, y - target_y) of the last knot of each human band: pulls free goals.
class GoalPull final : public hanav::Term {
 public:
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::TermSignature signature() const override { return {TermBands::kHuman, 1, 2, TermPlacement::kGoal, false}; }
  bool evaluate(const hanav::TermInput& in, std::span<double> r, double*) const override {
    r[0] = in.human[0].x - 9.0;
    r[1] = in.human[0].y + 1.0;
    return true;
  }
};

opt::Band straight(int n, double y, double x0 = 0.0, double step = 0.3) {
  opt::Band b;
  for (int i = 0; i < n; ++i) b.push_back({x0 + step * i, y, 0.0, i + 1 < n ? 0.3 : 0.0});
  return b;
}

struct Joint {
  explicit Joint(int humans, int robot_knots = 6, int human_knots = 6) {
    robot = straight(robot_knots, 0.0);
    for (int h = 0; h < humans; ++h) human_knots_.push_back(straight(human_knots, 1.0 + h, 10.0 * (h + 1)));
    for (int h = 0; h < humans; ++h) bands.push_back({&human_knots_[static_cast<std::size_t>(h)], 11 + h, 0.2 + 0.1 * h});
  }
  opt::Band robot;
  std::vector<opt::Band> human_knots_;
  std::vector<opt::HumanBand> bands;
};

// Per row, the widest column span and whether the columns ascend.
struct RowShape {
  int widest = 0;
  bool ascending = true;
};
RowShape row_shape(const opt::BandProblem& p) {
  std::vector<int> rows(static_cast<std::size_t>(p.jacobian_nonzeros())), cols(rows.size());
  p.jacobian_structure(rows, cols);
  std::map<int, std::vector<int>> by_row;
  for (std::size_t e = 0; e < rows.size(); ++e) by_row[rows[e]].push_back(cols[e]);
  RowShape shape;
  for (const auto& [row, c] : by_row) {
    shape.ascending = shape.ascending && std::is_sorted(c.begin(), c.end()) && std::adjacent_find(c.begin(), c.end()) == c.end();
    shape.widest = std::max(shape.widest, c.back() - c.front());
  }
  return shape;
}

TEST(BandProblemHumans, VariablesAreOrderedByTimeSlice) {
  Joint j(2);
  const PairTerm term(TermBands::kRobotAndHuman);
  const opt::BoundTerm bound[] = {{&term, 1.0, false, "pair"}};
  opt::BandProblem p;
  p.build(j.robot, j.bands, bound);
  // Per band: dt_0, then 4 variables for knots 1..4, none for the fixed goal: 17 each.
  ASSERT_EQ(p.num_variables(), 3 * 17);
  const auto groups = p.groups();
  ASSERT_EQ(groups.size(), 3u * 5u);
  // Slice 0: the three dt_0, slice 1: robot knot 1, human 1 knot 1, human 2 knot 1, ...
  EXPECT_EQ(groups[0].size, 1);
  EXPECT_EQ(groups[1].size, 1);
  EXPECT_EQ(groups[2].size, 1);
  EXPECT_EQ(groups[3].offset, 3);
  EXPECT_EQ(groups[3].size, 4);
  const auto x = p.values();
  EXPECT_DOUBLE_EQ(x[3], 0.3);   // robot knot 1, x
  EXPECT_DOUBLE_EQ(x[7], 10.3);  // human 1 knot 1, x
  EXPECT_DOUBLE_EQ(x[11], 20.3); // human 2 knot 1, x
  EXPECT_DOUBLE_EQ(x[12], 2.0);  // human 2 knot 1, y
  // A robot-human window at knot i spans two neighbouring groups of one slice, not the robot band.
  const RowShape shape = row_shape(p);
  EXPECT_TRUE(shape.ascending);
  EXPECT_LE(shape.widest, 4 * 2 - 1 + 4);  // at most robot knot i .. human 2 knot i
}

TEST(BandProblemHumans, RobotAndHumanWindowsPairKnotsByIndexUpToTheShorterBand) {
  Joint j(1, /*robot_knots=*/7, /*human_knots=*/4);
  const PairTerm term(TermBands::kRobotAndHuman);
  const opt::BoundTerm bound[] = {{&term, 1.0, false, "pair"}};
  opt::BandProblem p;
  p.build(j.robot, j.bands, bound);
  EXPECT_EQ(p.num_bound_windows(), 4);  // knots 0..3 of both bands
  std::vector<double> r(static_cast<std::size_t>(p.num_residuals()));
  term.seen.clear();
  ASSERT_TRUE(p.residuals(r));
  ASSERT_EQ(term.seen.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(r[static_cast<std::size_t>(2 * i)], -10.0);   // robot x - human x at the same index
    EXPECT_DOUBLE_EQ(r[static_cast<std::size_t>(2 * i + 1)], -1.0);
    const hanav::TermInput& in = term.seen[static_cast<std::size_t>(i)];
    EXPECT_EQ(in.first_index, i);
    EXPECT_EQ(in.band_size, 7);
    EXPECT_EQ(in.human_band_size, 4);
    EXPECT_EQ(in.human_index, 0);
    EXPECT_EQ(in.human_id, 11);
    EXPECT_DOUBLE_EQ(in.human_radius, 0.2);
    EXPECT_NEAR(in.time_at_first, 0.3 * i, 1e-12);
    EXPECT_NEAR(in.human_time_at_first, 0.3 * i, 1e-12);
    EXPECT_TRUE(in.human2.empty());
    EXPECT_EQ(in.human2_index, -1);
  }
}

TEST(BandProblemHumans, HumanPairWindowsCoverEveryUnorderedPairOnce) {
  Joint j(3);
  const PairTerm term(TermBands::kHumanPair);
  const opt::BoundTerm bound[] = {{&term, 1.0, false, "human pair"}};
  opt::BandProblem p;
  p.build(j.robot, j.bands, bound);
  // Knots 0..4 have variables (the goal knots are fixed): 5 windows per pair, 3 pairs.
  EXPECT_EQ(p.num_bound_windows(), 15);
  std::vector<double> r(static_cast<std::size_t>(p.num_residuals()));
  term.seen.clear();
  ASSERT_TRUE(p.residuals(r));
  std::map<std::pair<int, int>, int> pairs;
  for (const hanav::TermInput& in : term.seen) {
    ++pairs[{in.human_id, in.human2_id}];
    EXPECT_TRUE(in.robot.empty());
    EXPECT_EQ(in.human.size(), 1u);
    EXPECT_EQ(in.human2.size(), 1u);
    EXPECT_LT(in.human_index, in.human2_index);
    EXPECT_DOUBLE_EQ(in.human_radius, 0.2 + 0.1 * (in.human_id - 11));
    EXPECT_DOUBLE_EQ(in.human2_radius, 0.2 + 0.1 * (in.human2_id - 11));
  }
  const std::map<std::pair<int, int>, int> expected{{{11, 12}, 5}, {{11, 13}, 5}, {{12, 13}, 5}};
  EXPECT_EQ(pairs, expected);
  // Human h starts at x = 10 (h + 1), y = 1 + h: pair (11, 13) differs by -20 m in x.
  for (std::size_t w = 0; w < term.seen.size(); ++w) {
    const hanav::TermInput& in = term.seen[w];
    EXPECT_DOUBLE_EQ(r[2 * w], -10.0 * (in.human2_id - in.human_id));
    EXPECT_DOUBLE_EQ(r[2 * w + 1], -1.0 * (in.human2_id - in.human_id));
  }
  EXPECT_TRUE(row_shape(p).ascending);
}

TEST(BandProblemHumans, AFreeHumanGoalIsAVariableWithAFixedTimeStep) {
  Joint j(1);
  j.bands[0].free_goal = true;
  const GoalPull pull;
  const opt::BoundTerm bound[] = {{&pull, 1.0, false, "goal pull"}};
  opt::BandProblem p;
  p.build(j.robot, j.bands, bound);
  EXPECT_EQ(p.num_variables(), 17 + 17 + 3);  // the human goal adds x, y, theta
  ASSERT_EQ(p.num_bound_windows(), 1);
  const hanav::ResidualBlock block = p.block(0);
  ASSERT_EQ(block.groups.size(), 1u);
  const hanav::VariableGroup& g = p.groups()[static_cast<std::size_t>(block.groups[0])];
  EXPECT_EQ(g.size, 3);
  EXPECT_EQ(g.angle_index, 2);
  // Move the goal to the pull's target through the flat view and commit: the band follows, dt stays 0.
  std::vector<double> x(p.values().begin(), p.values().end());
  x[static_cast<std::size_t>(g.offset)] = 9.0;
  x[static_cast<std::size_t>(g.offset + 1)] = -1.0;
  p.set_values(x);
  std::vector<double> r(2);
  ASSERT_TRUE(p.residuals(r));
  EXPECT_DOUBLE_EQ(r[0], 0.0);
  EXPECT_DOUBLE_EQ(r[1], 0.0);
  p.commit();
  EXPECT_DOUBLE_EQ(j.human_knots_[0].back().x, 9.0);
  EXPECT_DOUBLE_EQ(j.human_knots_[0].back().y, -1.0);
  EXPECT_DOUBLE_EQ(j.human_knots_[0].back().dt, 0.0);
  // A fixed goal (the default) has no variables: the pull binds nothing.
  Joint fixed(1);
  opt::BandProblem q;
  q.build(fixed.robot, fixed.bands, bound);
  EXPECT_EQ(q.num_bound_windows(), 0);
}

TEST(BandProblemHumans, BlockViewAgreesWithTheFlatViewOnJointWindows) {
  Joint j(2);
  j.bands[1].free_goal = true;
  const PairTerm robot_human(TermBands::kRobotAndHuman, 2);
  const PairTerm pair(TermBands::kHumanPair, 2);
  const GoalPull pull;
  const opt::BoundTerm bound[] = {{&robot_human, 2.0, false, "rh"}, {&pair, 0.5, false, "hh"}, {&pull, 1.0, false, "pull"}};
  opt::BandProblem p;
  p.build(j.robot, j.bands, bound);
  // Perturb every variable so that no window is symmetric.
  std::vector<double> x(p.values().begin(), p.values().end());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += 0.01 * static_cast<double>(i % 7) - 0.02;
  p.set_values(x);
  std::vector<double> flat(static_cast<std::size_t>(p.num_residuals()));
  ASSERT_TRUE(p.residuals(flat));
  // Jacobian: numeric terms, so entries are central differences; compare with differences of the
  // flat residuals themselves.
  std::vector<double> values(static_cast<std::size_t>(p.jacobian_nonzeros()));
  std::vector<int> rows(values.size()), cols(values.size());
  p.jacobian_structure(rows, cols);
  ASSERT_TRUE(p.jacobian_values(values));
  const double h = 1e-6;
  for (std::size_t e = 0; e < values.size(); e += 5) {
    std::vector<double> xp = x, xm = x, rp(flat.size()), rm(flat.size());
    xp[static_cast<std::size_t>(cols[e])] += h;
    xm[static_cast<std::size_t>(cols[e])] -= h;
    p.set_values(xp);
    ASSERT_TRUE(p.residuals(rp));
    p.set_values(xm);
    ASSERT_TRUE(p.residuals(rm));
    const auto row = static_cast<std::size_t>(rows[e]);
    EXPECT_NEAR(values[e], (rp[row] - rm[row]) / (2 * h), 1e-6) << "entry " << e;
  }
  p.set_values(x);
  for (int b = 0; b < p.num_blocks(); ++b) {
    const hanav::ResidualBlock block = p.block(b);
    std::vector<const double*> group_values;
    for (const int g : block.groups) group_values.push_back(x.data() + p.groups()[static_cast<std::size_t>(g)].offset);
    std::vector<double> r(static_cast<std::size_t>(block.residual_count));
    ASSERT_TRUE(p.evaluate_block(b, group_values, r.data(), nullptr));
    for (int i = 0; i < block.residual_count; ++i)
      EXPECT_EQ(r[static_cast<std::size_t>(i)], flat[static_cast<std::size_t>(block.residual_offset + i)]) << "block " << b;
  }
  EXPECT_TRUE(row_shape(p).ascending);
}

TEST(BandProblemHumans, JointBandwidthGrowsWithTheHumansNotWithTheBandLength) {
  // The widest Jacobian row of a 2-knot robot-human window over k human bands: robot knot i to human
  // k's knot i + 1 (the next slice starts 4 (1 + k) columns on, human k sits 4 k into it),
  // 4 (1 + k) + 4 k + 3 = 8 k + 7 columns, whatever the band length (band after
  // band it would be about 4 n).
  for (const int knots : {10, 50}) {
    for (const int humans : {1, 3}) {
      Joint j(humans, knots, knots);
      const PairTerm term(TermBands::kRobotAndHuman, 2);
      const opt::BoundTerm bound[] = {{&term, 1.0, false, "pair"}};
      opt::BandProblem p;
      p.build(j.robot, j.bands, bound);
      EXPECT_EQ(row_shape(p).widest, 8 * humans + 7) << knots << " knots, " << humans << " humans";
    }
  }
}

}  // namespace

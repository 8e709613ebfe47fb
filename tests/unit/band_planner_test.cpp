// The band problem and the band planner: variables and fixed knots, Jacobian structure and values,
// block evaluation, angle wrapping, TEB band handling, and every bad input of issue #3 giving a
// failure status and a zero command, with the next cycle starting clean.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <limits>
#include <random>

#include "framework/config/param_validation.hpp"
#include "framework/optim/band_planner.hpp"
#include "framework/pipeline/plugin_host_impl.hpp"
#include "framework/plugin_host/plugin_registry.hpp"
#include "hanav/sdk/penalties.hpp"

namespace hf = hanav::framework;
namespace opt = hanav::framework::optim;
using hanav::Knot;

namespace {

// r = (x0 - 2 x1 + x2, y0 - 2 y1 + y2): straightens the band. Analytic Jacobian.
class SmoothTerm final : public hanav::Term {
 public:
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::TermSignature signature() const override {
    return {hanav::TermBands::kRobot, 3, 2, hanav::TermPlacement::kEveryWindow, true};
  }
  bool evaluate(const hanav::TermInput& in, std::span<double> r, double* j) const override {
    r[0] = in.robot[0].x - 2 * in.robot[1].x + in.robot[2].x;
    r[1] = in.robot[0].y - 2 * in.robot[1].y + in.robot[2].y;
    if (j != nullptr) {
      std::fill_n(j, 2 * 12, 0.0);
      j[0] = 1, j[4] = -2, j[8] = 1;        // d r0 / d x_k
      j[12 + 1] = 1, j[12 + 5] = -2, j[12 + 9] = 1;  // d r1 / d y_k
    }
    return true;
  }
};

// r = dt_0 (time optimal). Analytic.
class TimeTerm final : public hanav::Term {
 public:
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::TermSignature signature() const override { return {hanav::TermBands::kRobot, 2, 1, hanav::TermPlacement::kEveryWindow, true}; }
  bool evaluate(const hanav::TermInput& in, std::span<double> r, double* j) const override {
    r[0] = in.robot[0].dt;
    if (j != nullptr) {
      std::fill_n(j, 8, 0.0);
      j[3] = 1.0;
    }
    return true;
  }
};

// r = max(0, |ds| / dt - 0.5) and heading alignment sin(theta_0 - atan2(ds)): numeric Jacobian.
class SpeedTerm final : public hanav::Term {
 public:
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::TermSignature signature() const override { return {hanav::TermBands::kRobot, 2, 2, hanav::TermPlacement::kEveryWindow, false}; }
  bool evaluate(const hanav::TermInput& in, std::span<double> r, double*) const override {
    if (nan_) return false;
    const double dx = in.robot[1].x - in.robot[0].x, dy = in.robot[1].y - in.robot[0].y;
    r[0] = std::max(0.0, std::hypot(dx, dy) / std::max(in.robot[0].dt, 1e-6) - 0.5);
    r[1] = std::hypot(dx, dy) > 1e-9 ? std::sin(in.robot[0].theta - std::atan2(dy, dx)) : 0.0;
    return true;
  }
  bool nan_ = false;
};

// r = max(0, |ds| / dt - 0.5): a speed limit alone (used as a constraint).
class SpeedLimitTerm final : public hanav::Term {
 public:
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::TermSignature signature() const override { return {hanav::TermBands::kRobot, 2, 1, hanav::TermPlacement::kEveryWindow, false}; }
  bool evaluate(const hanav::TermInput& in, std::span<double> r, double*) const override {
    const double dx = in.robot[1].x - in.robot[0].x, dy = in.robot[1].y - in.robot[0].y;
    r[0] = std::max(0.0, std::hypot(dx, dy) / std::max(in.robot[0].dt, 1e-6) - 0.5);
    return true;
  }
};

// A constraint no band can meet (g = 1 > 0 everywhere): the planner must refuse the result.
// A term with nothing to do after prepare (as dynamic_obstacle without humans): `rows_after_prepare`
// residuals per window; counts evaluate calls.
class IdleTerm final : public hanav::Term {
 public:
  explicit IdleTerm(int rows_after_prepare) : rows_(rows_after_prepare) {}
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::Status prepare(const hanav::TermCycle&) override {
    prepared_ = true;
    return {};
  }
  hanav::TermSignature signature() const override {
    return {hanav::TermBands::kRobot, 1, prepared_ ? rows_ : 1, hanav::TermPlacement::kInterior, true};
  }
  bool evaluate(const hanav::TermInput&, std::span<double> r, double* j) const override {
    ++calls_;
    std::fill(r.begin(), r.end(), 0.0);
    if (j != nullptr) std::fill_n(j, r.size() * 4, 0.0);
    return true;
  }
  mutable int calls_ = 0;

 private:
  int rows_;
  bool prepared_ = false;
};

class ImpossibleConstraintTerm final : public hanav::Term {
 public:
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::TermSignature signature() const override {
    hanav::TermSignature s{hanav::TermBands::kRobot, 2, 1, hanav::TermPlacement::kEveryWindow, true};
    s.constraint_rows = 1;
    return s;
  }
  bool evaluate(const hanav::TermInput&, std::span<double> r, double* j) const override {
    r[0] = 0.0;
    if (j != nullptr) std::fill_n(j, 8, 0.0);
    return true;
  }
  bool evaluate_constraints(const hanav::TermInput& in, std::span<double> g, double* j) const override {
    g[0] = 1.0 + 0.0 * in.robot[0].x;
    if (j != nullptr) std::fill_n(j, 8, 0.0);
    return true;
  }
};

hanav::Path straight_path(double length, double step = 0.1) {
  hanav::Path p;
  for (double x = 0.0; x <= length + 1e-9; x += step) p.push_back({x, 0.0, 0.0});
  return p;
}

// One cycle of `planner` from the origin along `path` to its end, seeing `world` (may be null).
opt::PlanResult plan_along(opt::BandPlanner& planner, const hanav::Path& path, const hanav::WorldSnapshot* world = nullptr) {
  opt::PlanRequest request;
  request.goal = path.back();
  request.global_path = &path;
  request.world = world;
  return planner.plan(request);
}

opt::Band wiggly_band(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  opt::Band b;
  for (int i = 0; i < n; ++i) b.push_back({0.5 * i + u(rng), u(rng), u(rng), i + 1 < n ? 0.3 + u(rng) : 0.0});
  return b;
}

}  // namespace

TEST(Band, InitialisationSkipsClosePointsAndKeepsStartAndGoal) {
  opt::Band band;
  opt::init_band_from_path(straight_path(4.0), {0.3, 0.4, 3}, band);
  ASSERT_GE(band.size(), 3u);
  EXPECT_DOUBLE_EQ(band.front().x, 0.0);
  EXPECT_NEAR(band.back().x, 4.0, 1e-9);
  EXPECT_DOUBLE_EQ(band.back().dt, 0.0);
  for (std::size_t i = 1; i + 1 < band.size(); ++i) {
    EXPECT_GE(band[i].x - band[i - 1].x, 0.4 - 1e-9);
    EXPECT_DOUBLE_EQ(band[i - 1].dt, 0.3);
  }
  // A two-point path still gives min_samples poses.
  opt::init_band_from_path({{0, 0, 0}, {1, 0, 0}}, {0.3, 0.4, 5}, band);
  EXPECT_EQ(band.size(), 5u);
}

TEST(Band, BackwardsInitialisationFacesBackAlongTheWayToAGoalBehind) {
  hanav::Path behind;  // the robot faces +x, the goal is 3 m behind it
  for (int i = 0; i <= 30; ++i) behind.push_back({-0.1 * i, 0.0, 0.0});
  opt::Band band;
  opt::init_band_from_path(behind, {0.3, 0.4, 3, false}, band);
  ASSERT_GE(band.size(), 4u);
  EXPECT_NEAR(std::abs(band[1].theta), std::numbers::pi, 1e-9) << "TEB default: facing along the path";
  opt::init_band_from_path(behind, {0.3, 0.4, 3, true}, band);
  for (std::size_t i = 1; i + 1 < band.size(); ++i) EXPECT_NEAR(band[i].theta, 0.0, 1e-9) << "reversing, i " << i;
  opt::init_band_from_path(straight_path(3.0), {0.3, 0.4, 3, true}, band);
  EXPECT_NEAR(band[1].theta, 0.0, 1e-9) << "a goal ahead is not affected";
}

TEST(Band, AutoResizeSplitsLongAndMergesShortSteps) {
  opt::Band band{{0, 0, 0, 1.0}, {1, 0, 0, 0.05}, {1.1, 0, 0, 0.3}, {2, 0, 0, 0.0}};
  const double duration = opt::band_duration(band);
  EXPECT_TRUE(opt::auto_resize(band, {0.3, 0.1, 3, 500}));
  EXPECT_NEAR(opt::band_duration(band), duration, 1e-12);
  for (std::size_t i = 0; i + 1 < band.size(); ++i) {
    EXPECT_LE(band[i].dt, 0.4 + 1e-12);
    EXPECT_GE(band[i].dt, 0.2 - 1e-12);
  }
  EXPECT_DOUBLE_EQ(band.front().x, 0.0);
  EXPECT_DOUBLE_EQ(band.back().x, 2.0);
  // max_samples caps the growth.
  opt::Band long_band{{0, 0, 0, 30.0}, {10, 0, 0, 0.0}};
  opt::auto_resize(long_band, {0.3, 0.1, 3, 20});
  EXPECT_LE(long_band.size(), 20u);
}

TEST(BandProblem, VariablesJacobianAndBlocksAgree) {
  SmoothTerm smooth;
  SpeedTerm speed;
  opt::Band band = wiggly_band(8, 3);
  const std::vector<opt::BoundTerm> terms{{&smooth, 4.0, false, "smooth"}, {&speed, 1.0, false, "speed"}};
  opt::BandProblem p;
  p.build(band, {}, terms);
  EXPECT_EQ(p.num_variables(), 1 + 4 * 6);        // dt_0, then x, y, theta, dt of 6 interior knots
  EXPECT_EQ(p.num_residuals(), 2 * 6 + 2 * 7);     // 6 windows of 3, 7 windows of 2
  ASSERT_EQ(p.groups().size(), 7u);
  EXPECT_EQ(p.groups()[0].size, 1);
  EXPECT_EQ(p.groups()[1].angle_index, 2);

  std::vector<double> r(static_cast<std::size_t>(p.num_residuals()));
  ASSERT_TRUE(p.residuals(r));
  // Weighted: sqrt(4) * the smooth residual of the first window.
  EXPECT_NEAR(r[0], 2.0 * (band[0].x - 2 * band[1].x + band[2].x), 1e-12);

  // Jacobian values against central differences of residuals().
  const int nnz = p.jacobian_nonzeros();
  std::vector<int> rows(static_cast<std::size_t>(nnz)), cols(static_cast<std::size_t>(nnz));
  std::vector<double> values(static_cast<std::size_t>(nnz));
  p.jacobian_structure(rows, cols);
  ASSERT_TRUE(p.jacobian_values(values));
  std::vector<double> x(p.values().begin(), p.values().end());
  for (int e = 0; e < nnz; ++e) {
    std::vector<double> xp = x, xm = x, rp(r.size()), rm(r.size());
    const double h = 1e-6;
    xp[static_cast<std::size_t>(cols[e])] += h;
    xm[static_cast<std::size_t>(cols[e])] -= h;
    p.set_values(xp);
    ASSERT_TRUE(p.residuals(rp));
    p.set_values(xm);
    ASSERT_TRUE(p.residuals(rm));
    p.set_values(x);
    EXPECT_NEAR(values[static_cast<std::size_t>(e)], (rp[rows[e]] - rm[rows[e]]) / (2 * h), 1e-5) << "entry " << e;
  }

  // evaluate_block at the current group values reproduces residuals().
  for (int b = 0; b < p.num_blocks(); ++b) {
    const hanav::ResidualBlock block = p.block(b);
    std::vector<const double*> gv;
    int columns = 0;
    for (int g : block.groups) {
      gv.push_back(p.values().data() + p.groups()[static_cast<std::size_t>(g)].offset);
      columns += p.groups()[static_cast<std::size_t>(g)].size;
    }
    std::vector<double> rb(static_cast<std::size_t>(block.residual_count)), jb(rb.size() * columns);
    ASSERT_TRUE(p.evaluate_block(b, gv, rb.data(), jb.data()));
    for (int i = 0; i < block.residual_count; ++i) EXPECT_NEAR(rb[i], r[block.residual_offset + i], 1e-12);
  }
}

TEST(BandProblem, UpdatesWrapAnglesAndCommitKeepsStartAndGoalFixed) {
  SmoothTerm smooth;
  opt::Band band = wiggly_band(5, 1);
  const Knot start = band.front(), goal = band.back();
  const std::vector<opt::BoundTerm> terms{{&smooth, 1.0, false, "smooth"}};
  opt::BandProblem p;
  p.build(band, {}, terms);
  std::vector<double> delta(static_cast<std::size_t>(p.num_variables()), 0.0);
  delta[static_cast<std::size_t>(p.groups()[1].offset + 2)] = 7.0;  // theta of knot 1
  p.apply_update(delta);
  const double theta = p.values()[static_cast<std::size_t>(p.groups()[1].offset + 2)];
  EXPECT_GT(theta, -M_PI);
  EXPECT_LE(theta, M_PI);
  EXPECT_NEAR(theta, hanav::normalize_angle(band[1].theta + 7.0), 1e-12);
  p.commit();
  EXPECT_DOUBLE_EQ(band.front().x, start.x);
  EXPECT_DOUBLE_EQ(band.front().theta, start.theta);
  EXPECT_DOUBLE_EQ(band.back().x, goal.x);
  EXPECT_DOUBLE_EQ(band.back().dt, 0.0);
  EXPECT_NEAR(band[1].theta, theta, 1e-12);
}

class BandPlannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    hf::PluginSearchPath path;
    path.entries = {HANAV_PLUGIN_DIR};
    ASSERT_TRUE(registry_.load_search_path(path).empty());
    configure_planner();
  }
  // The planner of these tests (smooth, time, speed terms and lm), plus `extra` when given, into
  // `target` (default: planner_).
  void configure_planner(hanav::RobotLimits robot = {}, hanav::Term* extra = nullptr, opt::BandPlanner* target = nullptr) {
    robot.max_vel_y = 0.0;
    hf::PluginPtr<hanav::Solver> solver;
    ASSERT_TRUE(registry_.create<hanav::Solver>("lm", solver));
    hanav::Params params;
    params.set("initial_damping", 1e-5);
    params.set("max_retries", std::int64_t{10});
    params.set("gradient_tolerance", 1e-10);
    params.set("step_tolerance", 1e-12);
    ASSERT_TRUE(solver->configure(params, host_));
    std::vector<opt::PlannerTerm> terms;
    speed_ = new SpeedTerm();
    terms.push_back({"smooth", hf::PluginPtr<hanav::Term>(new SmoothTerm()), 1.0, false, false});
    terms.push_back({"time", hf::PluginPtr<hanav::Term>(new TimeTerm()), 1.0, false, false});
    terms.push_back({"speed", hf::PluginPtr<hanav::Term>(speed_), 10.0, false, true});
    if (extra != nullptr) terms.push_back({"extra", hf::PluginPtr<hanav::Term>(extra), 1.0, false, false});
    ASSERT_TRUE((target != nullptr ? *target : planner_).configure({}, robot, std::move(terms), std::move(solver), "lm"));
  }
  // A 3 m straight way from the origin over `costmap` (the feasibility tests).
  opt::PlanResult plan_on(const hanav::Costmap& costmap) {
    opt::PlanRequest request;
    const hanav::Path path = straight_path(3.0);
    request.goal = path.back();
    request.global_path = &path;
    request.costmap = &costmap;
    return planner_.plan(request);
  }
  opt::PlanResult plan(const hanav::Path& path, hanav::Pose2D robot = {0, 0, 0}) {
    opt::PlanRequest request;
    request.robot.pose = robot;
    request.goal = path.empty() ? hanav::Pose2D{} : path.back();
    request.global_path = &path;
    return planner_.plan(request);
  }
  void expect_failure(const opt::PlanResult& r, const std::string& text) {
    EXPECT_FALSE(r.status) << text;
    EXPECT_NE(r.status.message().find(text), std::string::npos) << r.status.message();
    EXPECT_EQ(r.command.vx, 0.0);
    EXPECT_EQ(r.command.vy, 0.0);
    EXPECT_EQ(r.command.omega, 0.0);
    EXPECT_TRUE(r.band.empty());
    // The next cycle starts clean and succeeds.
    speed_->nan_ = false;
    const opt::PlanResult next = plan(straight_path(3.0));
    EXPECT_TRUE(next.status) << next.status.message();
  }

  void add_term(hanav::Term* extra) { configure_planner({}, extra, &other_); }
  opt::PlanResult plan_other(const hanav::Path& path) {
    opt::PlanRequest request;
    request.goal = path.back();
    request.global_path = &path;
    return other_.plan(request);
  }
  opt::BandPlanner other_;

  hf::PluginRegistry registry_;
  hf::PluginHostImpl host_{"test", hanav::RobotLimits{}};
  opt::BandPlanner planner_;
  SpeedTerm* speed_ = nullptr;
};

TEST_F(BandPlannerTest, PlansAStraightBandAndCommandsForward) {
  const opt::PlanResult r = plan(straight_path(3.0));
  ASSERT_TRUE(r.status) << r.status.message();
  ASSERT_GE(r.band.size(), 3u);
  EXPECT_GT(r.command.vx, 0.1);
  EXPECT_LE(r.command.vx, hanav::RobotLimits{}.max_vel_x + 1e-12);
  EXPECT_NEAR(r.command.omega, 0.0, 1e-3);
  EXPECT_GT(r.solver_iterations, 0);
  for (const Knot& k : r.band) EXPECT_NEAR(k.y, 0.0, 1e-6);
  // Speed limit 0.5 m/s is a penalty: the band ends up close to it.
  for (std::size_t i = 0; i + 1 < r.band.size(); ++i) {
    EXPECT_LT(std::hypot(r.band[i + 1].x - r.band[i].x, r.band[i + 1].y - r.band[i].y) / r.band[i].dt, 0.6);
  }
  EXPECT_EQ(r.trajectory.size(), r.band.size());
  EXPECT_GT(r.trajectory.back().t, 0.0);
}

TEST_F(BandPlannerTest, SameInputSameOutput) {
  const opt::PlanResult a = plan(straight_path(3.0));
  planner_.reset();
  const opt::PlanResult b = plan(straight_path(3.0));
  ASSERT_EQ(a.band.size(), b.band.size());
  for (std::size_t i = 0; i < a.band.size(); ++i) {
    EXPECT_EQ(a.band[i].x, b.band[i].x);
    EXPECT_EQ(a.band[i].dt, b.band[i].dt);
  }
  EXPECT_EQ(a.command.vx, b.command.vx);
}

TEST_F(BandPlannerTest, EmptyOrSinglePointPath) {
  expect_failure(plan({}), "at least two poses");
  expect_failure(plan({{1, 1, 0}}), "at least two poses");
}

TEST_F(BandPlannerTest, GoalEqualToStart) {
  // Beyond the goal tolerance check: a path that goes nowhere while the goal is elsewhere is still
  // planned; a path whose only content is the start with the goal on it is "reached".
  const opt::PlanResult r = plan({{0, 0, 0}, {0, 0, 0}});
  EXPECT_TRUE(r.goal_reached);
  EXPECT_EQ(r.command.vx, 0.0);
}

TEST_F(BandPlannerTest, NanInPathOrRobotState) {
  hanav::Path path = straight_path(2.0);
  path[5].y = std::numeric_limits<double>::quiet_NaN();
  expect_failure(plan(path), "NaN");
  expect_failure(plan(straight_path(2.0), {std::numeric_limits<double>::quiet_NaN(), 0, 0}), "NaN");
}

TEST_F(BandPlannerTest, ZeroLimits) {
  hanav::RobotLimits zero;
  zero.max_vel_x = 0.0;
  configure_planner(zero);
  const opt::PlanResult r = plan(straight_path(2.0));
  EXPECT_FALSE(r.status);
  EXPECT_NE(r.status.message().find("velocity limits are zero"), std::string::npos);
  EXPECT_EQ(r.command.vx, 0.0);
}

TEST_F(BandPlannerTest, SolverFailureOnNanResiduals) {
  speed_->nan_ = true;
  expect_failure(plan(straight_path(3.0)), "failed");
}

// A term that counts its prepare() calls (and adds nothing).
class CountingTerm final : public hanav::Term {
 public:
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::Status prepare(const hanav::TermCycle&) override {
    ++prepared;
    return {};
  }
  hanav::TermSignature signature() const override { return {hanav::TermBands::kRobot, 2, 0, hanav::TermPlacement::kEveryWindow, true}; }
  bool evaluate(const hanav::TermInput&, std::span<double>, double*) const override { return true; }
  int prepared = 0;
};

TEST_F(BandPlannerTest, ATermIsUsedOnlyInItsModes) {
  hf::PluginPtr<hanav::Solver> solver;
  ASSERT_TRUE(registry_.create<hanav::Solver>("lm", solver));
  std::vector<opt::PlannerTerm> terms;
  auto* backoff_only = new CountingTerm();
  auto* always = new CountingTerm();
  terms.push_back({"time", hf::PluginPtr<hanav::Term>(new TimeTerm()), 1.0, false, false});
  terms.push_back({"backoff_only", hf::PluginPtr<hanav::Term>(backoff_only), 1.0, false, false, {false, false, false, true}});
  terms.push_back({"always", hf::PluginPtr<hanav::Term>(always), 1.0, false, false});
  opt::BandPlanner planner;
  ASSERT_TRUE(planner.configure({}, hanav::RobotLimits{}, std::move(terms), std::move(solver), "lm"));
  const hanav::Path path = straight_path(2.0);
  opt::PlanRequest request;
  request.goal = path.back();
  request.global_path = &path;
  request.mode = hanav::PlanningMode::kDualBand;
  (void)planner.plan(request);
  EXPECT_EQ(backoff_only->prepared, 0) << "not in DualBand";
  const int after_dual = always->prepared;
  EXPECT_GT(after_dual, 0);
  request.mode = hanav::PlanningMode::kBackoff;
  (void)planner.plan(request);
  EXPECT_GT(backoff_only->prepared, 0) << "in Backoff";
  EXPECT_GT(always->prepared, after_dual);
}

TEST_F(BandPlannerTest, ConstraintRoleIsRefusedByALeastSquaresSolver) {
  hf::PluginPtr<hanav::Solver> solver;
  ASSERT_TRUE(registry_.create<hanav::Solver>("lm", solver));
  std::vector<opt::PlannerTerm> terms;
  terms.push_back({"nodes.local.terms.0", hf::PluginPtr<hanav::Term>(new TimeTerm()), 1.0, true, false});
  opt::BandPlanner planner;
  const hanav::Status s = planner.configure({}, hanav::RobotLimits{}, std::move(terms), std::move(solver), "lm");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("cannot handle constraints"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("nodes.local.terms.0"), std::string::npos);
}

TEST_F(BandPlannerTest, InfeasibleFirstPosesGiveZeroCommand) {
  hanav::Costmap costmap(hanav::GridGeometry{100, 40, 0.05, -0.5, -1.0});
  int mx = 0, my = 0;
  ASSERT_TRUE(costmap.world_to_map(0.3, 0.0, mx, my));
  for (int dx = -3; dx <= 3; ++dx)
    for (int dy = -20; dy < 20; ++dy) costmap.set(static_cast<unsigned>(mx + dx), static_cast<unsigned>(my + dy), hanav::cost::kLethal);
  const opt::PlanResult r = plan_on(costmap);
  EXPECT_FALSE(r.status);
  EXPECT_NE(r.status.message().find("not feasible"), std::string::npos) << r.status.message();
  EXPECT_EQ(r.command.vx, 0.0);
}

TEST_F(BandPlannerTest, ARobotStandingOnAnInscribedCellMayPlanAwayFromIt) {
  // The robot's own pose is not tested (it is where it is): only the poses ahead and the segments
  // between them. Here everything ahead is free.
  hanav::Costmap costmap(hanav::GridGeometry{100, 40, 0.05, -0.5, -1.0});
  int mx = 0, my = 0;
  ASSERT_TRUE(costmap.world_to_map(0.0, 0.0, mx, my));
  costmap.set(static_cast<unsigned>(mx), static_cast<unsigned>(my), hanav::cost::kInscribed);
  const opt::PlanResult r = plan_on(costmap);
  EXPECT_TRUE(r.status) << r.status.message();
  EXPECT_GT(r.command.vx, 0.0);
}

TEST_F(BandPlannerTest, AThinWallBetweenTwoPosesIsFoundOnTheSegment) {
  // One cell (5 cm) of wall across the way at x in [0.30, 0.35): the poses lie about 0.1 m apart and
  // may straddle it; the segment between them is sampled every half cell.
  hanav::Costmap costmap(hanav::GridGeometry{100, 40, 0.05, -0.5, -1.0});
  int mx = 0, my = 0;
  ASSERT_TRUE(costmap.world_to_map(0.32, 0.0, mx, my));
  for (int dy = -20; dy < 20; ++dy) costmap.set(static_cast<unsigned>(mx), static_cast<unsigned>(my + dy), hanav::cost::kLethal);
  const opt::PlanResult r = plan_on(costmap);
  EXPECT_FALSE(r.status);
  EXPECT_NE(r.status.message().find("not feasible"), std::string::npos) << r.status.message();
}

TEST_F(BandPlannerTest, LeavingAnInscribedCellAWorseCellAheadIsStillRefused) {
  // The robot stands on an inscribed cell; the lethal wall ahead counts (only cells no worse than the
  // one it leaves are accepted on the way out).
  hanav::Costmap costmap(hanav::GridGeometry{100, 40, 0.05, -0.5, -1.0});
  int mx = 0, my = 0;
  ASSERT_TRUE(costmap.world_to_map(0.0, 0.0, mx, my));
  for (int dx = 0; dx <= 3; ++dx) costmap.set(static_cast<unsigned>(mx + dx), static_cast<unsigned>(my), hanav::cost::kInscribed);
  for (int dx = 4; dx <= 8; ++dx)
    for (int dy = -20; dy < 20; ++dy) costmap.set(static_cast<unsigned>(mx + dx), static_cast<unsigned>(my + dy), hanav::cost::kLethal);
  const opt::PlanResult r = plan_on(costmap);
  EXPECT_FALSE(r.status);
  EXPECT_NE(r.status.message().find("cost 254"), std::string::npos) << r.status.message();
}

TEST_F(BandPlannerTest, ATermWithoutAConstraintFormCannotBeAConstraint) {
  hf::PluginPtr<hanav::Solver> solver;
  ASSERT_TRUE(registry_.create<hanav::Solver>("ipopt", solver));
  std::vector<opt::PlannerTerm> terms;
  terms.push_back({"nodes.local.terms.2", hf::PluginPtr<hanav::Term>(new SpeedLimitTerm()), 1.0, true, false});
  opt::BandPlanner planner;
  const hanav::Status s = planner.configure({}, hanav::RobotLimits{}, std::move(terms), std::move(solver), "ipopt");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("offers no hard-constraint form"), std::string::npos) << s.message();
}

// The real `velocity` and `acceleration` terms as hard constraints under ipopt, with time-optimality pushing against it.
TEST_F(BandPlannerTest, IpoptHoldsTheVelocityLimitsAsHardConstraints) {
  hanav::RobotLimits robot;
  robot.max_vel_y = 0.0;
  hf::PluginHostImpl host("nodes.local.terms", robot);
  const auto make = [&](const char* kind_name, hanav::PluginKind kind, hf::PluginPtr<hanav::Plugin>& out) {
    const hf::RegisteredPlugin* entry = registry_.find(kind, kind_name);
    ASSERT_NE(entry, nullptr) << kind_name;
    ASSERT_TRUE(registry_.create(kind, kind_name, out));
    hanav::Params params;
    ASSERT_TRUE(hf::default_params(entry->descriptor.schema, params));
    ASSERT_TRUE(out->configure(params, host));
  };
  hf::PluginPtr<hanav::Plugin> solver, velocity, acceleration, time;
  make("ipopt", hanav::PluginKind::kSolver, solver);
  make("velocity", hanav::PluginKind::kTerm, velocity);
  make("acceleration", hanav::PluginKind::kTerm, acceleration);
  make("time_optimal", hanav::PluginKind::kTerm, time);
  const auto as_term = [](hf::PluginPtr<hanav::Plugin>& p) {
    return hf::PluginPtr<hanav::Term>(static_cast<hanav::Term*>(p.release()), p.get_deleter());
  };
  std::vector<opt::PlannerTerm> terms;
  terms.push_back({"smooth", hf::PluginPtr<hanav::Term>(new SmoothTerm()), 1.0, false, false});
  terms.push_back({"time_optimal", as_term(time), 10.0, false, false});
  terms.push_back({"velocity", as_term(velocity), 1.0, true, false});
  terms.push_back({"acceleration", as_term(acceleration), 1.0, true, false});
  opt::BandPlannerSettings settings;
  settings.feasibility_check_poses = 0;
  settings.inner_iterations = 50;
  settings.solve_budget_ms = 10000.0;
  opt::BandPlanner planner;
  ASSERT_TRUE(planner.configure(settings, robot,std::move(terms),
                                hf::PluginPtr<hanav::Solver>(static_cast<hanav::Solver*>(solver.release()), solver.get_deleter()),
                                "ipopt"));
  const hanav::Path path = straight_path(3.0);
  opt::PlanRequest request;
  request.goal = path.back();
  request.global_path = &path;
  const opt::PlanResult r = planner.plan(request);
  ASSERT_TRUE(r.status) << r.status.message();
  double fastest = 0.0, hardest = 0.0, previous = 0.0;
  for (std::size_t i = 0; i + 1 < r.band.size(); ++i) {
    // TEB's speed (mission_spec.md §1.2): chord / dt signed by fast_sigmoid(100 * forward).
    const double dx = r.band[i + 1].x - r.band[i].x, dy = r.band[i + 1].y - r.band[i].y;
    const double forward = dx * std::cos(r.band[i].theta) + dy * std::sin(r.band[i].theta);
    const double v = std::hypot(dx, dy) / r.band[i].dt * hanav::sdk::fast_sigmoid(100.0 * forward);
    fastest = std::max(fastest, v);
    // TEB's interior acceleration: 2 (v2 - v1) / (dt1 + dt2).
    if (i > 0) hardest = std::max(hardest, std::abs(2.0 * (v - previous) / (r.band[i - 1].dt + r.band[i].dt)));
    previous = v;
  }
  EXPECT_LE(hardest, robot.acc_lim_x + 1e-3);
  // As a penalty, weight 10 on time pushes the speed past max_vel_x; as a constraint it holds.
  EXPECT_LE(fastest, robot.max_vel_x + 1e-3);
  EXPECT_GT(fastest, 0.5 * robot.max_vel_x);
}

TEST_F(BandPlannerTest, APlanThatBreaksAHardConstraintIsNeverHandedOut) {
  const hf::RegisteredPlugin* entry = registry_.find(hanav::PluginKind::kSolver, "ipopt");
  ASSERT_NE(entry, nullptr);
  hf::PluginPtr<hanav::Solver> solver;
  ASSERT_TRUE(registry_.create<hanav::Solver>("ipopt", solver));
  hanav::Params params;
  ASSERT_TRUE(hf::default_params(entry->descriptor.schema, params));
  ASSERT_TRUE(solver->configure(params, host_));
  std::vector<opt::PlannerTerm> terms;
  terms.push_back({"smooth", hf::PluginPtr<hanav::Term>(new SmoothTerm()), 1.0, false, false});
  terms.push_back({"impossible", hf::PluginPtr<hanav::Term>(new ImpossibleConstraintTerm()), 1.0, true, false});
  opt::BandPlannerSettings settings;
  settings.feasibility_check_poses = 0;
  settings.solve_budget_ms = 10000.0;
  opt::BandPlanner planner;
  ASSERT_TRUE(planner.configure(settings, hanav::RobotLimits{}, std::move(terms), std::move(solver), "ipopt"));
  const opt::PlanResult r = plan_along(planner, straight_path(3.0));
  ASSERT_FALSE(r.status);
  EXPECT_NE(r.status.message().find("hard constraints"), std::string::npos) << r.status.message();
  EXPECT_EQ(r.command.vx, 0.0);
  EXPECT_TRUE(r.band.empty());
}

namespace {

TEST_F(BandPlannerTest, ATermWithNoResidualsAfterPrepareBindsNoWindow) {
  auto* idle = new IdleTerm(0);
  add_term(idle);
  const opt::PlanResult r = plan_other(straight_path(3.0));
  ASSERT_TRUE(r.status) << r.status.message();
  EXPECT_EQ(idle->calls_, 0);
  EXPECT_GT(r.command.vx, 0.1);
}

TEST_F(BandPlannerTest, TooManyResidualsAfterPrepareIsAFailureNotACrash) {
  add_term(new IdleTerm(hanav::kMaxTermResiduals + 1));
  const opt::PlanResult r = plan_other(straight_path(3.0));
  EXPECT_FALSE(r.status);
  EXPECT_NE(r.status.message().find("residuals per window after prepare"), std::string::npos) << r.status.message();
  EXPECT_EQ(r.command.vx, 0.0);
}

}  // namespace

// The liveness guard (issue #15): a robot whose base never moves makes no progress along the path;
// with nobody in the way the planner reports `stalled` after stall_timeout_s (10 s), with a zero
// command and a dropped band, and the next cycle plans again from the global path.
TEST_F(BandPlannerTest, LivenessGuardReportsAStallAndStartsOver) {
  const hanav::Path path = straight_path(3.0);
  hanav::WorldSnapshot world;
  int first_stall = -1;
  for (int cycle = 0; cycle < 150 && first_stall < 0; ++cycle) {
    world.time = 0.1 * cycle;
    const opt::PlanResult r = plan_along(planner_, path, &world);
    if (r.status.code() == hanav::StatusCode::kStalled) {
      first_stall = cycle;
      EXPECT_NE(r.status.message().find("stalled"), std::string::npos) << r.status.message();
      EXPECT_EQ(r.command.vx, 0.0);
      EXPECT_EQ(r.command.omega, 0.0);
      EXPECT_TRUE(r.band.empty());
    } else {
      ASSERT_TRUE(r.status) << "cycle " << cycle << ": " << r.status.message();
      EXPECT_GT(r.command.vx, 0.1);  // it keeps asking to move: only the base does not
    }
  }
  EXPECT_EQ(first_stall, 100);  // 10.0 s after the first cycle
  world.time += 0.1;
  const opt::PlanResult next = plan_along(planner_, path, &world);
  EXPECT_TRUE(next.status) << next.status.message();
  EXPECT_GT(next.command.vx, 0.1);
}

// A human beside the band is a reason to wait: no stall however long the robot stands.
TEST_F(BandPlannerTest, LivenessGuardWaitsWhileAHumanIsInTheWay) {
  const hanav::Path path = straight_path(3.0);
  hanav::WorldSnapshot world;
  world.humans.push_back({1, {1.5, 1.0, 0.0}, {}, 0.3, hanav::HumanState::kUnknown, 0.0});
  for (int cycle = 0; cycle < 300; ++cycle) {
    world.time = 0.1 * cycle;
    const opt::PlanResult r = plan_along(planner_, path, &world);
    ASSERT_TRUE(r.status) << "cycle " << cycle << ": " << r.status.message();
  }
}

// A solver that throws, or that reports success with a NaN cost, mid-episode: a failure status and a
// zero command, never a crash (issue #15, bad input).
class MisbehavingSolver final : public hanav::Solver {
 public:
  explicit MisbehavingSolver(bool throws) : throws_(throws) {}
  hanav::Status configure(const hanav::Params&, hanav::PluginHost&) override { return {}; }
  hanav::SolverCapabilities capabilities() const override { return {}; }
  hanav::SolveResult solve(hanav::ProblemView&, const hanav::SolveOptions&) override {
    if (throws_) throw std::runtime_error("solver exploded");
    hanav::SolveResult r;
    r.status = hanav::SolveStatus::kConverged;
    r.iterations = 1;
    r.final_cost = std::numeric_limits<double>::quiet_NaN();
    return r;
  }

 private:
  bool throws_;
};

TEST_F(BandPlannerTest, ASolverThatThrowsOrReturnsNaNGivesAZeroCommandAndAStatus) {
  for (const bool throws : {true, false}) {
    opt::BandPlanner planner;
    std::vector<opt::PlannerTerm> terms;
    terms.push_back({"time", hf::PluginPtr<hanav::Term>(new TimeTerm()), 1.0, false, false});
    ASSERT_TRUE(planner.configure({}, hanav::RobotLimits{}, std::move(terms),
                                  hf::PluginPtr<hanav::Solver>(new MisbehavingSolver(throws)), "bad"));
    const opt::PlanResult r = plan_along(planner, straight_path(3.0));
    EXPECT_FALSE(r.status);
    EXPECT_NE(r.status.message().find(throws ? "solver exploded" : "numerical_failure"), std::string::npos)
        << r.status.message();
    EXPECT_EQ(r.command.vx, 0.0);
    EXPECT_EQ(r.command.omega, 0.0);
    EXPECT_TRUE(r.band.empty());
  }
}

// HATEB in closed loop (issue #8, label `scenario`): `hanav run` of a human crossing in open space
// and a human coming head-on in a wide corridor with the hateb_local pipeline. The robot reaches its
// goal without contact, the discs keep at least min_human_robot_dist (0.6 m) apart, and the plans
// the run logged (plans.csv) show the human's band bending away from the robot's.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../unit/cli_support.hpp"

namespace fs = std::filesystem;
using hanav::testing::run_hanav;

namespace {

const std::string kSource = HANAV_SOURCE_DIR;
constexpr double kSafetyDistance = 0.6;  // hateb_local's human_robot_safety min_human_robot_dist

struct Knot {
  double x, y, theta;
};
// plans.csv: per cycle time, band (0 robot, else human id) -> knots.
using Plans = std::map<double, std::map<int, std::vector<Knot>>>;

Plans read_plans(const fs::path& file) {
  Plans plans;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // t,band,knot,x,y,theta,knot_t
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell[7];
    for (std::string& c : cell) std::getline(row, c, ',');
    plans[std::stod(cell[0])][std::stoi(cell[1])].push_back({std::stod(cell[3]), std::stod(cell[4]), std::stod(cell[5])});
  }
  return plans;
}

// The largest sideways bend of a human band away from the robot over all cycles (m): at each knot,
// the human knot's offset from the line the human faces at its first knot, counted when the robot's
// knot of the same index lies on the other side of that line.
double largest_bend_away(const Plans& plans, int human) {
  double best = 0.0;
  for (const auto& [t, bands] : plans) {
    const auto h = bands.find(human);
    const auto r = bands.find(0);
    if (h == bands.end() || r == bands.end() || h->second.size() < 2) continue;
    const Knot& o = h->second.front();
    const double dx = std::cos(o.theta), dy = std::sin(o.theta);
    for (std::size_t i = 1; i < h->second.size() && i < r->second.size(); ++i) {
      const double human_side = dx * (h->second[i].y - o.y) - dy * (h->second[i].x - o.x);
      const double robot_side = dx * (r->second[i].y - o.y) - dy * (r->second[i].x - o.x);
      if (human_side * robot_side < 0.0) best = std::max(best, std::abs(human_side));
    }
  }
  return best;
}

class HatebScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(HatebScenario, ReachesTheGoalKeepsTheSafetyDistanceAndTheHumanBandBendsAway) {
  const std::string scenario = GetParam();
  const fs::path out = fs::path(::testing::TempDir()) / ("hateb_" + scenario);
  fs::remove_all(out);
  const auto r = run_hanav("run " + kSource + "/configs/scenarios/" + scenario +
                           ".yaml --set run.pipeline=../pipelines/hateb_local.yaml --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("expect success              holds"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("expect collisions           holds"), std::string::npos) << r.out;
  std::ifstream metrics_file(out / "metrics.json");
  const nlohmann::json metrics = nlohmann::json::parse(metrics_file);
  EXPECT_TRUE(metrics["success"].get<bool>());
  EXPECT_EQ(metrics["collisions"].get<int>(), 0);
  EXPECT_GE(metrics["min_clearance"].get<double>(), kSafetyDistance) << "discs closer than the safety distance";
  const Plans plans = read_plans(out / "plans.csv");
  ASSERT_FALSE(plans.empty());
  int cycles_with_a_human_band = 0;
  for (const auto& [t, bands] : plans) cycles_with_a_human_band += bands.count(1) > 0 ? 1 : 0;
  EXPECT_GT(cycles_with_a_human_band, 10) << "the human was planned as a band";
  EXPECT_GT(largest_bend_away(plans, 1), 0.1) << "the human's band never bent away from the robot's";
  // The trajectory picture draws plans of chosen cycles.
  std::ifstream svg_file(out / "trajectory.svg");
  const std::string svg((std::istreambuf_iterator<char>(svg_file)), std::istreambuf_iterator<char>());
  EXPECT_NE(svg.find("class=\"plan\""), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(HumanBands, HatebScenario, ::testing::Values("open_space_crossing", "wide_corridor"));

}  // namespace

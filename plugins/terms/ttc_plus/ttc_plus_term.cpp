#include "ttc_plus_term.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "hanav/sdk/penalties.hpp"
#include "terms/common/social_geometry.hpp"

namespace hanav::plugins {

ParamSchema TtcPlusTerm::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("ttcplus_threshold", 5.0)
                 .unit("s")
                 .at_least(0.0)
                 .doc("ttc+ below which the penalty starts (CoHAN ttcplus_threshold)"));
  schema.add(ParamSpec::real("ttcplus_timer", 1.0)
                 .unit("s")
                 .doc("band time a conflict must last before its windows are penalised (CoHAN PR2 yaml 1.0; cfg 20, "
                      "constructor 5); <= 0: no timer"));
  schema.add(ParamSpec::boolean("near_miss", true)
                 .doc("approaching pairs that never touch get the cosine-weighted time of closest approach (CoHAN's "
                      "branch, NaN there); false: +inf, what CoHAN's NaN amounts to"));
  schema.add(ParamSpec::boolean("dual_band_only", true).doc("bind only in DualBand mode, as CoHAN (isMode == 0)"));
  schema.add(ParamSpec::boolean("scale", false)
                 .doc("multiply the penalty by alpha / ‖C‖² (CoHAN scale_human_robot_ttcplus_c)"));
  schema.add(
      ParamSpec::real("alpha", 1.0).at_least(0.0).doc("the scale's numerator (CoHAN human_robot_ttcplus_scale_alpha)"));
  schema.add(ParamSpec::real("weight_human_robot_ttcplus", 1.0)
                 .at_least(0.0)
                 .doc("relative weight of the residual (CoHAN weight_human_robot_ttcplus, PR2 yaml 1.0)"));
  return schema;
}

Status TtcPlusTerm::configure(const Params& params, PluginHost& host) {
  threshold_ = params.real("ttcplus_threshold");
  timer_ = params.real("ttcplus_timer");
  near_miss_ = params.boolean("near_miss");
  dual_band_only_ = params.boolean("dual_band_only");
  scale_ = params.boolean("scale");
  alpha_ = params.real("alpha");
  sqrt_weight_ = std::sqrt(params.real("weight_human_robot_ttcplus"));
  robot_radius_ = host.robot().footprint_radius;
  if (!std::isfinite(robot_radius_) || robot_radius_ < 0.0) {
    return Status::invalid(std::string(host.instance_name()) +
                           ": the robot's footprint_radius must be a finite number >= 0");
  }
  if (!std::isfinite(timer_))
    return Status::invalid(std::string(host.instance_name()) + ": ttcplus_timer must be finite");
  return Status::ok();
}

TermSignature TtcPlusTerm::signature() const {
  return {.bands = TermBands::kRobotAndHuman,
          .window = 2,
          .residuals = residuals_,
          .placement = TermPlacement::kEveryWindow,
          .analytic_jacobian = true};
}

double TtcPlusTerm::ttc_plus(const terms::PairSegments& s, double combined_radius,
                             terms::PairGradient* gradient) const {
  if (gradient != nullptr) *gradient = {};
  const double c_sq = s.px * s.px + s.py * s.py;
  if (c_sq <= combined_radius * combined_radius) return 0.0;
  const double vx = s.vrx - s.vhx;
  const double vy = s.vry - s.vhy;
  const double c_dot_v = s.px * vx + s.py * vy;
  // [CP] edge_human_robot_ttcplus.h: "if (C_dot_V > 0 && human_vel.norm() > 0)", else +inf.
  if (!(c_dot_v > 0.0) || !(s.vhx * s.vhx + s.vhy * s.vhy > 0.0)) return std::numeric_limits<double>::infinity();
  const double t = terms::pair_time_to_collision(s, combined_radius, gradient);
  if (std::isfinite(t) || !near_miss_) return t;
  // f < 0: (C·V / (‖C‖‖V‖)) · (C·V − √max(f, 0)) / ‖V‖² = (C·V)² / (‖C‖ ‖V‖³).
  const double c = std::sqrt(c_sq);
  const double v_sq = vx * vx + vy * vy;
  const double w = std::sqrt(v_sq);
  const double denominator = c * v_sq * w;
  const double value = c_dot_v * c_dot_v / denominator;
  if (gradient != nullptr) {
    // d/dC = 2 (C·V) V / (‖C‖‖V‖³) − value C / ‖C‖²;  d/dV = 2 (C·V) C / (‖C‖‖V‖³) − 3 value V / ‖V‖².
    const double k = 2.0 * c_dot_v / denominator;
    const double dvx = k * s.px - 3.0 * value * vx / v_sq;
    const double dvy = k * s.py - 3.0 * value * vy / v_sq;
    *gradient = {k * vx - value * s.px / c_sq, k * vy - value * s.py / c_sq, dvx, dvy, -dvx, -dvy};
  }
  return value;
}

Status TtcPlusTerm::prepare(const TermCycle& cycle) {
  epsilon_ = cycle.penalty_epsilon;
  const bool mode_allows = !dual_band_only_ || cycle.mode == PlanningMode::kDualBand;
  // Without a human band no window is bound whatever the count: 0 only gates real bands.
  residuals_ = mode_allows || cycle.banded_humans.empty() ? 1 : 0;
  armed_.resize(cycle.banded_humans.size());
  const std::span<const Knot> robot = cycle.robot_band;
  for (std::size_t k = 0; k < cycle.banded_humans.size(); ++k) {
    const BandedHuman& human = cycle.banded_humans[k];
    const std::size_t n = std::min(robot.size(), human.band.size());
    std::vector<std::uint8_t>& armed = armed_[k];
    armed.assign(n > 0 ? n - 1 : 0, 0);
    // CoHAN's counters (r_dt, r_dt_miss), per human band and per cycle, in band order.
    double conflict = 0.0;
    double miss = 0.0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const terms::PairSegments s = terms::pair_segments(robot.subspan(i, 2), human.band.subspan(i, 2));
      const double dt = std::max(robot[i].dt, 0.0);
      const bool finite = s.finite() && std::isfinite(ttc_plus(s, robot_radius_ + human.radius, nullptr));
      if (finite) {
        conflict += dt;
        miss = 0.0;
        armed[i] = conflict >= timer_ ? 1 : 0;
      } else {
        miss += dt;
        if (miss >= 5.0 * timer_) conflict = miss = 0.0;
      }
    }
  }
  return Status::ok();
}

bool TtcPlusTerm::armed(int human_index, int pair) const {
  if (timer_ <= 0.0) return true;
  if (human_index < 0 || human_index >= static_cast<int>(armed_.size())) return false;
  const std::vector<std::uint8_t>& a = armed_[static_cast<std::size_t>(human_index)];
  return pair >= 0 && pair < static_cast<int>(a.size()) && a[static_cast<std::size_t>(pair)] != 0;
}

bool TtcPlusTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  if (residuals.empty()) return true;
  const terms::PairSegments s = terms::pair_segments(input.robot, input.human);
  if (!s.finite()) return false;
  double e = 0.0;
  terms::PairGradient de;  // zero unless the penalty is active
  if (armed(input.human_index, input.first_index)) {
    terms::PairGradient dttc;
    const double t = ttc_plus(s, robot_radius_ + input.human_radius, jacobian != nullptr ? &dttc : nullptr);
    if (std::isfinite(t) && t < threshold_ + epsilon_) {
      e = sdk::penalty_bound_from_below(t, threshold_, epsilon_);
      de = {-dttc.px, -dttc.py, -dttc.vrx, -dttc.vry, -dttc.vhx, -dttc.vhy};
    }
    if (scale_) e = terms::scale_by_inverse_square_distance(e, alpha_, s, jacobian != nullptr ? &de : nullptr, de);
  }
  residuals[0] = sqrt_weight_ * e;
  if (!std::isfinite(residuals[0])) return false;
  if (jacobian != nullptr) terms::write_pair_row(jacobian, 0, sqrt_weight_, s, de);
  return true;
}

}  // namespace hanav::plugins

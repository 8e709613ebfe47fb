#include "keep_right_term.hpp"

#include <cmath>

#include "hanav/register.hpp"
#include "hanav/sdk/penalties.hpp"

namespace my_hanav_terms {

hanav::ParamSchema KeepRightTerm::schema() {
  return {hanav::ParamSpec::real("offset_m", 0.3)
              .unit("m")
              .range(0.0, 5.0)
              .doc("how far right of the start-goal line the robot should pass")};
}

hanav::Status KeepRightTerm::configure(const hanav::Params& params, hanav::PluginHost& /*host*/) {
  // The host has checked the type and range against schema(); nothing can be wrong here.
  offset_m_ = params.real("offset_m");
  return hanav::Status::ok();
}

hanav::TermSignature KeepRightTerm::signature() const {
  return {.bands = hanav::TermBands::kRobot,
          .window = 1,
          .residuals = 1,
          .placement = hanav::TermPlacement::kInterior,
          .analytic_jacobian = true};
}

hanav::Status KeepRightTerm::prepare(const hanav::TermCycle& cycle) {
  if (cycle.robot_band.empty()) return hanav::Status::invalid("keep_right: the robot band has no knots");
  const hanav::Knot& start = cycle.robot_band.front();
  const hanav::Knot& goal = cycle.robot_band.back();
  double dx = goal.x - start.x;
  double dy = goal.y - start.y;
  const double length = std::hypot(dx, dy);
  if (length < 1e-3) {  // no line through two coincident points: use the start heading
    dx = std::cos(start.theta);
    dy = std::sin(start.theta);
  } else {
    dx /= length;
    dy /= length;
  }
  origin_x_ = start.x;
  origin_y_ = start.y;
  normal_x_ = -dy;  // the direction rotated by +90 degrees points to the left
  normal_y_ = dx;
  return hanav::Status::ok();
}

bool KeepRightTerm::evaluate(const hanav::TermInput& input, std::span<double> residuals, double* jacobian) const {
  const hanav::Knot& knot = input.robot[0];
  const double lateral = normal_x_ * (knot.x - origin_x_) + normal_y_ * (knot.y - origin_y_);
  residuals[0] = hanav::sdk::penalty_bound_from_above(lateral, -offset_m_, 0.0);
  if (jacobian != nullptr) {
    const bool active = residuals[0] > 0.0;
    jacobian[0] = active ? normal_x_ : 0.0;  // d r / d x
    jacobian[1] = active ? normal_y_ : 0.0;  // d r / d y
    jacobian[2] = 0.0;                       // d r / d theta
    jacobian[3] = 0.0;                       // d r / d dt
  }
  return std::isfinite(residuals[0]);
}

}  // namespace my_hanav_terms

namespace {

void register_my_terms(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<my_hanav_terms::KeepRightTerm>(
      "keep_right", "1.0.0", "robot passes at least offset_m to the right of the start-goal line",
      my_hanav_terms::KeepRightTerm::schema()));
}

}  // namespace

HANAV_PLUGIN_LIBRARY(register_my_terms)

#include "kinematics_diff_drive_term.hpp"

#include <algorithm>
#include <cmath>

#include "hanav/sdk/penalties.hpp"
#include "terms/common/band_kinematics.hpp"
#include "terms/common/penalty_derivatives.hpp"

namespace hanav::plugins {

namespace {
using terms::column;
using terms::kTheta;
using terms::kX;
using terms::kY;
}  // namespace

ParamSchema KinematicsDiffDriveTerm::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::real("weight_nh", 1000.0)
                 .at_least(0.0)
                 .doc("relative weight of the non-holonomic arc condition (TEB weight_kinematics_nh)"));
  schema.add(ParamSpec::real("weight_forward_drive", 1.0)
                 .at_least(0.0)
                 .doc("relative weight of the backward-motion penalty (TEB weight_kinematics_forward_drive)"));
  return schema;
}

Status KinematicsDiffDriveTerm::configure(const Params& params, PluginHost& /*host*/) {
  sqrt_weight_nh_ = std::sqrt(params.real("weight_nh"));
  sqrt_weight_forward_drive_ = std::sqrt(params.real("weight_forward_drive"));
  return Status::ok();
}

TermSignature KinematicsDiffDriveTerm::signature() const {
  return {.bands = TermBands::kRobot,
          .window = 2,
          .residuals = 2,
          .placement = TermPlacement::kEveryWindow,
          .analytic_jacobian = true};
}

bool KinematicsDiffDriveTerm::evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const {
  const Knot& a = input.robot[0];
  const Knot& b = input.robot[1];
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const terms::Heading heading_a = heading_(a);
  const terms::Heading heading_b = heading_(b);
  const double ca = heading_a.cos;
  const double sa = heading_a.sin;
  const double cb = heading_b.cos;
  const double sb = heading_b.sin;
  const double arc = (ca + cb) * dy - (sa + sb) * dx;
  const double forward = dx * ca + dy * sa;
  residuals[0] = sqrt_weight_nh_ * std::abs(arc);
  residuals[1] = sqrt_weight_forward_drive_ * sdk::penalty_bound_from_below(forward, 0.0, 0.0);

  if (jacobian != nullptr) {
    std::fill_n(jacobian, 2 * 2 * kKnotSize, 0.0);
    double* nh = jacobian;
    double* fd = jacobian + 2 * kKnotSize;
    const double sign = sqrt_weight_nh_ * (arc >= 0.0 ? 1.0 : -1.0);
    nh[column(0, kX)] = sign * (sa + sb);
    nh[column(0, kY)] = -sign * (ca + cb);
    nh[column(0, kTheta)] = sign * (-sa * dy - ca * dx);
    nh[column(1, kX)] = -sign * (sa + sb);
    nh[column(1, kY)] = sign * (ca + cb);
    nh[column(1, kTheta)] = sign * (-sb * dy - cb * dx);
    const double slope = sqrt_weight_forward_drive_ * terms::penalty_bound_from_below_derivative(forward, 0.0, 0.0);
    fd[column(0, kX)] = -slope * ca;
    fd[column(0, kY)] = -slope * sa;
    fd[column(0, kTheta)] = slope * (-dx * sa + dy * ca);
    fd[column(1, kX)] = slope * ca;
    fd[column(1, kY)] = slope * sa;
  }
  return std::isfinite(residuals[0]) && std::isfinite(residuals[1]);
}

}  // namespace hanav::plugins

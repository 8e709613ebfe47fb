// The differential-drive kinematics residuals of one band segment, shared by the robot's
// `kinematics_diff_drive` term and the humans' `human_kinematics` term (TEB EdgeKinematicsDiffDrive;
// mission_spec.md §1.5 and §2.2; CoHAN `g2o_types/edge_kinematics.h`; Rösmann et al., ROBOTIK 2012).
//
// What it is for: with knots a = s_i, b = s_i+1 and Δs = b − a (positions):
//
//   r0 = √weight_nh            · |(cos θa + cos θb) Δy − (sin θa + sin θb) Δx|
//   r1 = √weight_forward_drive · penalty_bound_from_below(Δs · (cos θa, sin θa), 0, 0)
//
// r0 is zero iff a and b lie on a common circular arc tangent to both headings; r1 penalises the
// backward component of the step (ε = 0, as TEB). The Jacobian (2 rows of the segment's 8 columns,
// term.hpp order) is analytic; at r0 = 0 it takes the + branch of |·|.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

#include "hanav/sdk/penalties.hpp"
#include "hanav/term.hpp"
#include "terms/common/band_kinematics.hpp"
#include "terms/common/penalty_derivatives.hpp"

namespace hanav::plugins::terms {

struct DiffDriveKinematics {
  double sqrt_weight_nh = 1.0;
  double sqrt_weight_forward_drive = 1.0;

  // `heading_a`, `heading_b` = heading_of(a), heading_of(b). `residuals.size() == 2`; `jacobian`
  // null or 2 x 8. False if a residual is not finite.
  bool evaluate(const Knot& a, const Knot& b, const Heading& heading_a, const Heading& heading_b,
                std::span<double> residuals, double* jacobian) const {
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    const double ca = heading_a.cos;
    const double sa = heading_a.sin;
    const double cb = heading_b.cos;
    const double sb = heading_b.sin;
    const double arc = (ca + cb) * dy - (sa + sb) * dx;
    const double forward = dx * ca + dy * sa;
    residuals[0] = sqrt_weight_nh * std::abs(arc);
    residuals[1] = sqrt_weight_forward_drive * sdk::penalty_bound_from_below(forward, 0.0, 0.0);

    if (jacobian != nullptr) {
      std::fill_n(jacobian, 2 * 2 * kKnotSize, 0.0);
      double* nh = jacobian;
      double* fd = jacobian + 2 * kKnotSize;
      const double sign = sqrt_weight_nh * (arc >= 0.0 ? 1.0 : -1.0);
      nh[column(0, kX)] = sign * (sa + sb);
      nh[column(0, kY)] = -sign * (ca + cb);
      nh[column(0, kTheta)] = sign * (-sa * dy - ca * dx);
      nh[column(1, kX)] = -sign * (sa + sb);
      nh[column(1, kY)] = sign * (ca + cb);
      nh[column(1, kTheta)] = sign * (-sb * dy - cb * dx);
      const double slope = sqrt_weight_forward_drive * penalty_bound_from_below_derivative(forward, 0.0, 0.0);
      fd[column(0, kX)] = -slope * ca;
      fd[column(0, kY)] = -slope * sa;
      fd[column(0, kTheta)] = slope * (-dx * sa + dy * ca);
      fd[column(1, kX)] = slope * ca;
      fd[column(1, kY)] = slope * sa;
    }
    return std::isfinite(residuals[0]) && std::isfinite(residuals[1]);
  }
};

}  // namespace hanav::plugins::terms

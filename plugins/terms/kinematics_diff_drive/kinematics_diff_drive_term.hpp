// `kinematics_diff_drive` term: a differential-drive robot moves along circular arcs and prefers to
// drive forward (TEB EdgeKinematicsDiffDrive; mission_spec.md §1.5; Rösmann et al., "Trajectory
// modification considering dynamic constraints of autonomous robots", ROBOTIK 2012).
//
// What it is for: one window per band segment (knots a = s_i, b = s_i+1), every segment. With
// Δs = b − a (positions):
//
//   r0 = √weight_nh            · |(cos θa + cos θb) Δy − (sin θa + sin θb) Δx|
//   r1 = √weight_forward_drive · penalty_bound_from_below(Δs · (cos θa, sin θa), 0, 0)
//
// r0 is zero iff a and b lie on a common circular arc tangent to both headings (equal angles of
// the chord with both headings); r1 penalises the backward component of the step (ε = 0, as TEB:
// otherwise it pushes the first knots away from the start). The Jacobian is analytic (TEB's
// linearizeOplus); at r0 = 0 it takes the + branch of |·|, so JᵀJ is the Gauss-Newton matrix of
// the squared arc condition on both sides. The residuals are terms::DiffDriveKinematics, shared
// with `human_kinematics`.
#pragma once

#include "hanav/params.hpp"
#include "hanav/term.hpp"
#include "terms/common/band_kinematics.hpp"
#include "terms/common/diff_drive_kinematics.hpp"

namespace hanav::plugins {

class KinematicsDiffDriveTerm final : public Term {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;

 private:
  terms::DiffDriveKinematics kinematics_;  // the residuals (terms/common/diff_drive_kinematics.hpp)
  terms::HeadingMemo heading_;             // cos, sin of the last knot (the next window's first; band_kinematics.hpp)
};

}  // namespace hanav::plugins

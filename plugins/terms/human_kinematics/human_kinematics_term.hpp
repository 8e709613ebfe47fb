// `human_kinematics` term: a human walks along smooth arcs and prefers to walk forward (HATEB
// EdgeKinematicsDiffDrive on the human bands, CoHAN AddEdgesKinematicsDiffDriveForHumans;
// mission_spec.md §2.2; CoHAN `g2o_types/edge_kinematics.h`).
//
// What it is for: with `model: non_holonomic`, one window per segment of every human band (knots
// a = s_i, b = s_i+1), the residuals of the robot `kinematics_diff_drive` term
// (terms::DiffDriveKinematics):
//
//   r0 = √weight_nh            · |(cos θa + cos θb) Δy − (sin θa + sin θb) Δx|
//   r1 = √weight_forward_drive · penalty_bound_from_below(Δs · (cos θa, sin θa), 0, 0)
//
// With `model: holonomic` the human may step sideways and backwards freely: the term has no
// residuals (signature().residuals == 0, no window is bound). CoHAN adds the diff-drive edge to
// every human band, with the robot's weights weight_kinematics_nh / weight_kinematics_forward_drive,
// even though its humans are otherwise holonomic (max_human_vel_y 0.4); that is the default here.
#pragma once

#include "hanav/params.hpp"
#include "hanav/term.hpp"
#include "terms/common/band_kinematics.hpp"
#include "terms/common/diff_drive_kinematics.hpp"

namespace hanav::plugins {

class HumanKinematicsTerm final : public Term {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;

  [[nodiscard]] bool holonomic() const { return holonomic_; }

 private:
  bool holonomic_ = false;
  terms::DiffDriveKinematics kinematics_;
  terms::HeadingMemo heading_;  // cos, sin of the last knot (the next window's first; band_kinematics.hpp)
};

}  // namespace hanav::plugins

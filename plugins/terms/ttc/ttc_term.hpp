// `ttc` term: penalises a short time to collision between the robot and a planned human (CoHAN
// EdgeHumanRobotTTC, [CP] `g2o_types/edge_human_robot_ttc.h`; mission_spec.md §2.3.3).
//
// What it is for: one window per segment pair i = 0 … min(n_r, n_h) − 2 (kRobotAndHuman, window 2:
// robot knots i, i+1, then human knots i, i+1). With C = p_h,i − p_r,i, V = v_r − v_h (segment
// velocities, terms/common/social_geometry.hpp), R = footprint_radius + r_h:
//
//   ttc = 0 if ‖C‖ ≤ R; else (C·V − √f) / ‖V‖² if C·V > 0 and f = (C·V)² − ‖V‖²(‖C‖² − R²) ≥ 0;
//         else +inf                     (hanav::sdk::disc_time_to_collision, the min_ttc metric's formula)
//   r0  = √weight_human_robot_ttc · penaltyBoundFromBelow(ttc, ttc_threshold, ε)   (0 for ttc = +inf)
//         × alpha / ‖C‖² if `scale`
//
// The Jacobian is analytic; ttc has a square-root singularity where the discs just graze (f → 0),
// so its gradient is large there.
#pragma once

#include "hanav/params.hpp"
#include "hanav/term.hpp"

namespace hanav::plugins {

class TtcTerm final : public Term {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  Status prepare(const TermCycle& cycle) override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;

 private:
  double threshold_ = 5.0;
  bool scale_ = false;
  double alpha_ = 1.0;
  double sqrt_weight_ = 1.0;
  double robot_radius_ = 0.34;
  double epsilon_ = 0.1;  // TermCycle's default until the first prepare
};

}  // namespace hanav::plugins

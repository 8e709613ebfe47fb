// `ttc_plus` term: CoHAN's TTC-plus between the robot and a moving planned human (EdgeHumanRobotTTCplus,
// [CP] `g2o_types/edge_human_robot_ttcplus.h`; mission_spec.md §2.3.4, quirk Q5).
//
// What it is for: one window per segment pair i = 0 … min(n_r, n_h) − 2 (kRobotAndHuman, window 2),
// with C, V, R as in the `ttc` term (terms/common/social_geometry.hpp) and f = (C·V)² − ‖V‖²(‖C‖² − R²):
//
//   ttc+ = 0                                   if ‖C‖ ≤ R
//        = (C·V − √f) / ‖V‖²                   if C·V > 0, ‖v_h‖ > 0 and f ≥ 0   (the ttc term's time)
//        = (C·V / (‖C‖‖V‖)) · (C·V) / ‖V‖²     if C·V > 0, ‖v_h‖ > 0, f < 0 and near_miss
//        = +inf                                otherwise
//   r0   = √weight_human_robot_ttcplus · penaltyBoundFromBelow(ttc+, ttcplus_threshold, ε)
//          (× alpha / ‖C‖² if `scale`), on armed windows only; 0 elsewhere and for ttc+ = +inf.
//
// Arming replaces CoHAN's function-static counters (shared by every edge of every human, kept across
// iterations and cycles): `prepare` walks each human band with the robot band as initialised this
// cycle, in band order, with CoHAN's counter rule per human — a finite ttc+ adds ΔT_r,i to the
// conflict time and clears the miss time, an infinite one adds ΔT_r,i to the miss time and clears
// both once it reaches 5 · ttcplus_timer — and arms window i when the conflict time has reached
// ttcplus_timer (≤ 0: every window). The near-miss branch is CoHAN's `else` with √f of a negative f
// (NaN in CoHAN, where it then counts as "no collision") taken as 0: the cosine-weighted time of
// closest approach. The term binds only in DualBand mode (`dual_band_only`), as CoHAN adds it only
// then. The Jacobian is analytic.
#pragma once

#include <cstdint>
#include <vector>

#include "hanav/params.hpp"
#include "hanav/term.hpp"

namespace hanav::plugins {

namespace terms {
struct PairSegments;  // terms/common/social_geometry.hpp
struct PairGradient;
}  // namespace terms

class TtcPlusTerm final : public Term {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  Status prepare(const TermCycle& cycle) override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;

  // Whether the window at `pair` of human band `human_index` is armed this cycle (for tests).
  [[nodiscard]] bool armed(int human_index, int pair) const;

 private:
  // ttc+ of a window (see the header comment), +inf when none; gradient over the pair quantities.
  [[nodiscard]] double ttc_plus(const terms::PairSegments& s, double combined_radius,
                                terms::PairGradient* gradient) const;

  double threshold_ = 5.0;
  double timer_ = 1.0;
  bool near_miss_ = true;
  bool dual_band_only_ = true;
  bool scale_ = false;
  double alpha_ = 1.0;
  double sqrt_weight_ = 1.0;
  double robot_radius_ = 0.34;
  double epsilon_ = 0.1;  // TermCycle's default until the first prepare
  int residuals_ = 1;
  std::vector<std::vector<std::uint8_t>> armed_;  // [human band][pair]
};

}  // namespace hanav::plugins

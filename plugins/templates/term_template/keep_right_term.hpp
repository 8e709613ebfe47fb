// `keep_right` term: the robot passes to the right of the straight line from the band's start to
// its goal, like a pedestrian keeping to the right of a corridor.
//
// What it is for: a small, complete example of a `term` plugin (hanav/term.hpp). Copy this folder,
// rename the class, and replace `evaluate`.
//
// The line runs through the first and last knots of the band as initialised this cycle
// (`TermCycle::robot_band`), oriented from start to goal. For a knot at p the signed lateral offset
// is s = n . (p - start), with n the line's left normal: s > 0 left of the line, s < 0 right of it.
// The residual is TEB's one-sided penalty (teb_local_planner `penalties.h`, hanav/sdk/penalties.hpp)
//
//   r = penalty_bound_from_above(s, -offset_m, 0) = max(0, s + offset_m),
//
// zero once the knot is at least `offset_m` right of the line, growing linearly to the left. The
// framework multiplies r by sqrt(weight), so the cost is weight * r^2. Only x and y enter r, so the
// analytic Jacobian is (n.x, n.y, 0, 0) where the penalty is active and zero elsewhere.
//
// When start and goal coincide (closer than 1 mm) the line takes the start knot's heading instead.
// Placement is `kInterior`: the fixed start and goal knots lie on the line and cannot move, so
// penalising them would only add a constant.
//
// A teaching example, not a tuned behaviour: the line is redrawn every cycle from the robot's
// current pose, so it is a preference for the right-hand side of the current approach, not a lane.
#pragma once

#include "hanav/params.hpp"
#include "hanav/term.hpp"

namespace my_hanav_terms {

class KeepRightTerm final : public hanav::Term {
 public:
  static hanav::ParamSchema schema();

  hanav::Status configure(const hanav::Params& params, hanav::PluginHost& host) override;
  [[nodiscard]] hanav::TermSignature signature() const override;
  hanav::Status prepare(const hanav::TermCycle& cycle) override;
  bool evaluate(const hanav::TermInput& input, std::span<double> residuals, double* jacobian) const override;

 private:
  double offset_m_ = 0.3;
  // The line of this cycle: a point on it and its left unit normal.
  double origin_x_ = 0.0;
  double origin_y_ = 0.0;
  double normal_x_ = 0.0;
  double normal_y_ = 1.0;
};

}  // namespace my_hanav_terms

// `human_via_point` term: keep each human band near the human's predicted path (HATEB EdgeViaPoint on
// the human bands, CoHAN AddEdgesViaPointsForHumans; mission_spec.md §2.2; CoHAN `g2o_types/edge_via_point.h`).
//
// What it is for: one window per interior knot k of every human band; r = √weight_viapoint ·
// ‖p_k − via‖ when a via point is attached to knot k of that band this cycle, else 0.
//
// `prepare`, per human band (TermCycle::banded_humans[h]):
//   1. Via points along BandedHuman::prediction as TEB updateViaPointsContainer picks them from a
//      plan: walking the path from its first pose, a pose becomes a via point when it is at least
//      via_point_separation from the previous via point (the first pose is the start, not a via
//      point). No prediction, or a separation <= 0: none.
//   2. Each via point is attached to the nearest knot of BandedHuman::band (first of equals),
//      clamped to [1, n−2] of the human band (its start and goal are fixed). CoHAN clamps with the
//      robot band's size (mission_spec.md §2.6 Q3), which can put a via point on a fixed knot or past
//      the human band; the human band's size is the evident intent. A knot keeps the via point
//      nearest to it (one residual per window), as the robot `via_point` term.
// When no band gets a via point the term has no residuals this cycle (signature().residuals == 0).
// The Jacobian is analytic: √weight · (p − via) / ‖p − via‖ (0 on the via point).
#pragma once

#include <optional>
#include <vector>

#include "hanav/params.hpp"
#include "hanav/term.hpp"

namespace hanav::plugins {

class HumanViaPointTerm final : public Term {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  [[nodiscard]] TermSignature signature() const override;
  Status prepare(const TermCycle& cycle) override;
  bool evaluate(const TermInput& input, std::span<double> residuals, double* jacobian) const override;

  // The via point the last prepare attached to knot `knot` of human band `human_index` (cold; tests).
  [[nodiscard]] std::optional<Point2D> via_point_at(int human_index, int knot) const;

 private:
  struct Attached {
    bool present = false;
    Point2D point;
    double distance = 0.0;  // to the knot of the band prepare saw
  };
  void attach(std::span<const Knot> band, const TimedPath& path, std::vector<Attached>& knots) const;

  double separation_ = 0.2;
  double sqrt_weight_ = 1.0;
  bool any_ = false;                          // a via point is attached somewhere this cycle
  std::vector<std::vector<Attached>> bands_;  // [human band][knot]
};

}  // namespace hanav::plugins

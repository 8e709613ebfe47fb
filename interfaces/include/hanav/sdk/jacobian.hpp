// Numeric differentiation and a Jacobian checker for `term` plugins.
//
// What it is for: the framework falls back on `numeric_jacobian` for terms without an analytic
// Jacobian; plugin authors call `check_jacobian` in their tests to compare an analytic Jacobian
// with the numeric one on the same knots:
//
//   hanav::sdk::JacobianCheck c = hanav::sdk::check_jacobian(term, input);
//   EXPECT_LT(c.max_abs_error, 1e-5) << c.describe();
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hanav/term.hpp"

namespace hanav::sdk {

// Number of Jacobian columns of a term: kKnotSize variables per knot of every band it reads.
inline int bands_read(TermBands bands) {
  return bands == TermBands::kRobotAndHuman || bands == TermBands::kHumanPair ? 2 : 1;
}
inline int jacobian_columns(const TermSignature& s) { return kKnotSize * s.window * bands_read(s.bands); }

// Central differences with step `h` over every knot variable. `scratch_robot` / `scratch_human` /
// `scratch_human2` must hold copies of the input's knots (they are perturbed and restored). Returns
// false on NaN.
inline bool numeric_jacobian(const Term& term, const TermInput& input, std::span<Knot> scratch_robot,
                             std::span<Knot> scratch_human, std::span<Knot> scratch_human2, std::span<double> plus,
                             std::span<double> minus, double* jacobian, double h = 1e-6) {
  const TermSignature s = term.signature();
  const int columns = jacobian_columns(s);
  const int m = s.residuals;
  TermInput probe = input;
  probe.robot = scratch_robot;
  probe.human = scratch_human;
  probe.human2 = scratch_human2;
  int column = 0;
  for (std::span<Knot> band : {scratch_robot, scratch_human, scratch_human2}) {
    for (Knot& knot : band) {
      double* vars[kKnotSize] = {&knot.x, &knot.y, &knot.theta, &knot.dt};
      for (double* v : vars) {
        const double saved = *v;
        *v = saved + h;
        const bool ok_plus = term.evaluate(probe, plus, nullptr);
        *v = saved - h;
        const bool ok_minus = term.evaluate(probe, minus, nullptr);
        *v = saved;
        if (!ok_plus || !ok_minus) return false;
        for (int r = 0; r < m; ++r) {
          const double d = (plus[r] - minus[r]) / (2.0 * h);
          if (!std::isfinite(d)) return false;
          jacobian[r * columns + column] = d;
        }
        ++column;
      }
    }
  }
  return column == columns;
}

// The ABI 1.0 form, for windows that read at most two bands (kept: plugins may call it).
inline bool numeric_jacobian(const Term& term, const TermInput& input, std::span<Knot> scratch_robot,
                             std::span<Knot> scratch_human, std::span<double> plus, std::span<double> minus,
                             double* jacobian, double h = 1e-6) {
  return numeric_jacobian(term, input, scratch_robot, scratch_human, {}, plus, minus, jacobian, h);
}

struct JacobianCheck {
  bool evaluated = false;      // both Jacobians could be computed
  double max_abs_error = 0.0;  // largest |analytic - numeric|
  int worst_row = -1;
  int worst_column = -1;
  [[nodiscard]] std::string describe() const {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "evaluated=%d max_abs_error=%.3g at row %d column %d (column = 4*knot + "
                  "{x,y,theta,dt})", evaluated ? 1 : 0, max_abs_error, worst_row, worst_column);
    return buffer;
  }
};

// Compares the term's analytic Jacobian with central differences at `input` (cold; allocates).
inline JacobianCheck check_jacobian(const Term& term, const TermInput& input, double h = 1e-6) {
  const TermSignature s = term.signature();
  const int columns = jacobian_columns(s);
  std::vector<Knot> robot(input.robot.begin(), input.robot.end());
  std::vector<Knot> human(input.human.begin(), input.human.end());
  std::vector<Knot> human2(input.human2.begin(), input.human2.end());
  std::vector<double> residuals(static_cast<std::size_t>(s.residuals));
  std::vector<double> plus(residuals.size()), minus(residuals.size());
  std::vector<double> analytic(residuals.size() * columns, 0.0), numeric(analytic.size(), 0.0);
  JacobianCheck check;
  if (!term.evaluate(input, residuals, analytic.data())) return check;
  if (!numeric_jacobian(term, input, robot, human, human2, plus, minus, numeric.data(), h)) return check;
  check.evaluated = true;
  for (std::size_t i = 0; i < analytic.size(); ++i) {
    const double e = std::abs(analytic[i] - numeric[i]);
    if (e > check.max_abs_error) {
      check.max_abs_error = e;
      check.worst_row = static_cast<int>(i) / columns;
      check.worst_column = static_cast<int>(i) % columns;
    }
  }
  return check;
}

}  // namespace hanav::sdk

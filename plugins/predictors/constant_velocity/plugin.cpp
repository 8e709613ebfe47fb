#include "constant_velocity_predictor.hpp"
#include "hanav/register.hpp"

namespace {
void register_constant_velocity(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::ConstantVelocityPredictor>(
      "constant_velocity", "1.0.0",
      "extrapolates each tracked human's velocity over the horizon, optionally along an arc (CoHAN "
      "human_path_prediction, velocity-based prediction)",
      hanav::plugins::ConstantVelocityPredictor::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_constant_velocity)

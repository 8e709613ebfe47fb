#include "hanav/register.hpp"
#include "social_force_model.hpp"

namespace {
void register_social_force(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::SocialForceModel>(
      "social_force", "1.0.0", "pedestrian walking to its goal by the Moussaid et al. 2009 social force model",
      hanav::plugins::SocialForceModel::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_social_force)

#include "hanav/register.hpp"
#include "kinematics_diff_drive_term.hpp"

namespace {
void register_kinematics_diff_drive(hanav::Registrar& registrar) {
  registrar.add(hanav::describe<hanav::plugins::KinematicsDiffDriveTerm>(
      "kinematics_diff_drive", "1.0.0",
      "differential-drive arc condition and forward-drive preference (TEB EdgeKinematicsDiffDrive)",
      hanav::plugins::KinematicsDiffDriveTerm::schema()));
}
}  // namespace

HANAV_PLUGIN_LIBRARY(register_kinematics_diff_drive)

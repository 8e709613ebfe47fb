# PR2 as configured in CoHAN's stage/morse navigation (mission_spec.md §1.8, "CoHAN PR2 yaml"):
# treated as holonomic, circular footprint r = 0.34 m.
hanav_robot: 1
name: pr2
description: Willow Garage PR2, limits of the CoHAN PR2 configuration (holonomic base)
model:
  max_vel_x: 0.7
  max_vel_x_backwards: 0.4
  max_vel_y: 0.7
  max_vel_theta: 1.2
  acc_lim_x: 0.3
  acc_lim_y: 0.3
  acc_lim_theta: 0.4
  footprint_radius: 0.34

# PR2 limits as a differential-drive robot (max_vel_y = 0), for non-holonomic comparisons.
hanav_robot: 1
name: pr2_diff
description: PR2 limits with a differential-drive base model
model:
  max_vel_x: 0.7
  max_vel_x_backwards: 0.4
  max_vel_y: 0.0
  max_vel_theta: 1.2
  acc_lim_x: 0.3
  acc_lim_y: 0.0
  acc_lim_theta: 0.4
  footprint_radius: 0.34

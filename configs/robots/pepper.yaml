# SoftBank Pepper: NAOqi move-config limits (ecosystem.md §5.1): 0.55 m/s, 2.0 rad/s,
# 0.55 m/s^2, 3.0 rad/s^2; omnidirectional base; footprint radius ~0.25 m (base 0.48 m wide).
hanav_robot: 1
name: pepper
description: SoftBank Pepper with NAOqi's default move limits (omnidirectional base)
model:
  max_vel_x: 0.55
  max_vel_x_backwards: 0.55
  max_vel_y: 0.55
  max_vel_theta: 2.0
  acc_lim_x: 0.55
  acc_lim_y: 0.55
  acc_lim_theta: 3.0
  footprint_radius: 0.25

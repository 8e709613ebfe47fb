// hanav values into the idlc-generated ROS 2 message structs (interfaces/idl/ros_msgs.idl).
//
// What it is for: the one place (for every DDS plugin) where hanav's planar types meet ROS's 3-D messages: z = 0, roll =
// pitch = 0, the heading as a quaternion about z, stamps in builtin_interfaces Time. Strings and
// sequences in the structs point at caller-owned memory (nothing here allocates).
#pragma once

#include <cstdint>

#include "hanav/dds/messages.hpp"
#include "hanav/types.hpp"

namespace hanav::dds {

// The wall clock (system_clock) in seconds since the Unix epoch: what ROS header stamps hold.
double wall_seconds();
// Seconds (>= 0, finite) to Time; negative or non-finite gives 0.
builtin_interfaces_msg_dds__Time_ to_time(double seconds);
// The yaw as the quaternion (0, 0, sin(yaw/2), cos(yaw/2)).
geometry_msgs_msg_dds__Quaternion_ to_quaternion(double yaw);
// The rotation's yaw about z, atan2(2(wz + xy), w² + x² − y² − z²): right for a quaternion of any
// length (not only unit ones); NaN for a zero or non-finite one.
double yaw_of(const geometry_msgs_msg_dds__Quaternion_& q);
geometry_msgs_msg_dds__Pose_ to_pose(const Pose2D& pose);
// vx, vy, omega as linear.x, linear.y, angular.z.
geometry_msgs_msg_dds__Twist_ to_twist(const Twist2D& twist);
// A colour for t in [0, span] (clamped): viridis from dark blue (0) to yellow (span), as the time
// colour of hanav's plots and the paper's figures.
std_msgs_msg_dds__ColorRGBA_ time_colour(double t, double span);

}  // namespace hanav::dds

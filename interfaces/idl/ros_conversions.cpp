#include "hanav/dds/ros_conversions.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

namespace hanav::dds {

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

builtin_interfaces_msg_dds__Time_ to_time(double seconds) {
  if (!(seconds >= 0.0) || !std::isfinite(seconds) || seconds >= 2147483647.0) return {0, 0};
  const double whole = std::floor(seconds);
  auto nanosec = static_cast<std::uint32_t>(std::llround((seconds - whole) * 1e9));
  auto sec = static_cast<std::int32_t>(whole);
  if (nanosec >= 1000000000u) {
    nanosec -= 1000000000u;
    ++sec;
  }
  return {sec, nanosec};
}

geometry_msgs_msg_dds__Quaternion_ to_quaternion(double yaw) {
  return {0.0, 0.0, std::sin(0.5 * yaw), std::cos(0.5 * yaw)};
}

double yaw_of(const geometry_msgs_msg_dds__Quaternion_& q) {
  const double n2 = q.x_ * q.x_ + q.y_ * q.y_ + q.z_ * q.z_ + q.w_ * q.w_;
  if (!(n2 > 1e-18) || !std::isfinite(n2)) return std::numeric_limits<double>::quiet_NaN();
  return std::atan2(2.0 * (q.w_ * q.z_ + q.x_ * q.y_), q.w_ * q.w_ + q.x_ * q.x_ - q.y_ * q.y_ - q.z_ * q.z_);
}

geometry_msgs_msg_dds__Pose_ to_pose(const Pose2D& pose) {
  return {{pose.x, pose.y, 0.0}, to_quaternion(pose.theta)};
}

geometry_msgs_msg_dds__Twist_ to_twist(const Twist2D& twist) {
  return {{twist.vx, twist.vy, 0.0}, {0.0, 0.0, twist.omega}};
}

std_msgs_msg_dds__ColorRGBA_ time_colour(double t, double span) {
  // Five stops of matplotlib's viridis (its published table at 0, 0.25, 0.5, 0.75, 1).
  static constexpr std::array<std::array<float, 3>, 5> kStops{{{0.267f, 0.005f, 0.329f},
                                                              {0.229f, 0.322f, 0.546f},
                                                              {0.128f, 0.567f, 0.551f},
                                                              {0.369f, 0.789f, 0.383f},
                                                              {0.993f, 0.906f, 0.144f}}};
  double u = span > 0.0 && !std::isnan(t) ? t / span : 0.0;  // +inf: the last colour
  u = std::clamp(u, 0.0, 1.0) * 4.0;
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(u), 3);
  const auto f = static_cast<float>(u - static_cast<double>(i));
  const auto mix = [&](int c) { return kStops[i][c] + f * (kStops[i + 1][c] - kStops[i][c]); };
  return {mix(0), mix(1), mix(2), 1.0f};
}

}  // namespace hanav::dds

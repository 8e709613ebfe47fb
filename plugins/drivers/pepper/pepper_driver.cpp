#include "pepper_driver.hpp"

#include <cmath>
#include <cstdio>

#include "hanav/dds/participant_params.hpp"
#include "hanav/dds/ros_conversions.hpp"

namespace hanav::plugins {

namespace {

double seconds(PepperDriver::Clock::duration d) { return std::chrono::duration<double>(d).count(); }


}  // namespace

ParamSchema PepperDriver::schema() {
  ParamSchema schema;
  dds::add_participant_params(schema);
  schema.add(ParamSpec::string("cmd_topic", "rt/cmd_vel").doc("naoqi_driver2 subscribes /cmd_vel (geometry_msgs/Twist)"));
  schema.add(ParamSpec::string("odom_topic", "rt/naoqi_driver/odom")
                 .doc("naoqi_driver2 publishes <namespace>/odom (nav_msgs/Odometry, 15 Hz; namespace naoqi_driver)"));
  // NAOqi move config (ecosystem.md §5.1): the default is Pepper's maximum; the minimum is NAOqi's.
  schema.add(ParamSpec::real("max_vel_xy", 0.55).unit("m/s").range(0.1, 0.55).doc("planar speed limit (MaxVelXY)"));
  schema.add(ParamSpec::real("max_vel_theta", 2.0).unit("rad/s").range(0.2, 2.0).doc("turn rate limit (MaxVelTheta)"));
  schema.add(ParamSpec::real("max_acc_xy", 0.55).unit("m/s^2").range(0.1, 0.55).doc("planar acceleration limit (MaxAccXY)"));
  schema.add(ParamSpec::real("max_acc_theta", 3.0).unit("rad/s^2").range(0.1, 3.0).doc("turn acceleration limit (MaxAccTheta)"));
  sources::add_odometry_params(schema, "odom");
  schema.add(ParamSpec::real("plan_timeout_s", 0.5)
                 .unit("s")
                 .range(0.05, 10.0)
                 .doc("the watchdog sends zero when no command came for this long"));
  schema.add(ParamSpec::real("odom_timeout_s", 0.5)
                 .unit("s")
                 .range(0.05, 10.0)
                 .doc("odometry older than this is stale: zero is sent, read_state fails"));
  schema.add(ParamSpec::real("watchdog_period_s", 0.05).unit("s").range(0.005, 1.0).doc("how often the watchdog checks"));
  schema.add(ParamSpec::real("zero_repeat_s", 1.0).unit("s").range(0.05, 10.0).doc("the watchdog repeats its zero this often while stale"));
  schema.add(ParamSpec::real("reflex_time_s", 1.0)
                 .unit("s")
                 .range(0.1, 30.0)
                 .doc("non-zero commands for this long while odometry stands still: suspected safety-reflex stop"));
  schema.add(ParamSpec::real("still_speed", 0.02).unit("m/s").range(0.0, 0.5).doc("odometry below this speed (and turn rate) is standing still"));
  schema.add(ParamSpec::real("still_turn_rate", 0.05).unit("rad/s").range(0.0, 1.0).doc("turn rate of standing still"));
  return schema;
}

Status PepperDriver::configure(const Params& params, PluginHost& host) {
  if (watchdog_.joinable()) return {StatusCode::kFailedPrecondition, std::string(host.instance_name()) + ": configured twice"};
  instance_ = std::string(host.instance_name());
  limits_ = {params.real("max_vel_xy"), params.real("max_vel_theta"), params.real("max_acc_xy"), params.real("max_acc_theta")};
  // Odometry faster than twice the limits is not Pepper's.
  if (Status s = odometry_.configure(params, instance_, 2.0 * limits_.max_speed, 2.0 * limits_.max_turn_rate); !s) return s;
  plan_timeout_s_ = params.real("plan_timeout_s");
  odom_timeout_s_ = params.real("odom_timeout_s");
  watchdog_period_s_ = params.real("watchdog_period_s");
  zero_repeat_s_ = params.real("zero_repeat_s");
  reflex_time_s_ = params.real("reflex_time_s");
  still_speed_ = params.real("still_speed");
  still_turn_rate_ = params.real("still_turn_rate");
  if (Status s = dds::open_participant(params, instance_, participant_); !s) return s;
  const std::string cmd_topic = params.string("cmd_topic");
  const std::string odom_topic = params.string("odom_topic");
  if (Status s = cmd_.open(participant_, cmd_topic); !s) return Status(s.code(), instance_ + ": cmd_topic '" + cmd_topic + "': " + s.message());
  if (Status s = odom_.open(participant_, odom_topic); !s) {
    return Status(s.code(), instance_ + ": odom_topic '" + odom_topic + "': " + s.message());
  }
  configured_at_ = Clock::now();
  watchdog_ = std::thread([this] { watchdog_loop(); });
  return Status::ok();
}

PepperDriver::~PepperDriver() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
    if (cmd_.is_open()) write(Twist2D{});
  }
  wake_.notify_all();
  if (watchdog_.joinable()) watchdog_.join();
}

Status PepperDriver::reset(const RobotState& /*initial*/) {
  return {StatusCode::kNotImplemented, instance_ + ": a real base cannot be placed (simulations use sim_base)"};
}

void PepperDriver::write(const Twist2D& twist) {
  (void)cmd_.write(dds::to_twist(twist));  // a failed write is seen as stale odometry soon after
  last_sent_ = twist;
}

void PepperDriver::drain_odometry(Clock::time_point now) {
  const double now_s = seconds(now.time_since_epoch());
  odom_.take_all([&](const nav_msgs_msg_dds__Odometry_& msg, const dds_sample_info_t& info) {
    RobotState state;
    if (const char* why = odometry_.accept(msg, info.publication_handle, now_s, odom_timeout_s_, state); why != nullptr) {
      ++rejected_odometry_;
      ++refused_since_send_;
      last_refusal_ = why;
      return;
    }
    latest_.pose = state.pose;
    latest_.velocity = state.velocity;
    latest_.stamp = static_cast<double>(msg.header_.stamp_.sec_) + 1e-9 * static_cast<double>(msg.header_.stamp_.nanosec_);
    odom_arrival_ = now;
  });
}

Status PepperDriver::refusals() {
  if (refused_since_send_ == 0) return Status::ok();
  char text[224];
  std::snprintf(text, sizeof text,
                ": refused %lld odometry sample(s) (%lld in all) since the last command, the last for %s (frame_id must "
                "be '%s')",
                static_cast<long long>(refused_since_send_), static_cast<long long>(rejected_odometry_), last_refusal_,
                odometry_.frame_id().c_str());
  refused_since_send_ = 0;
  return Status::invalid(instance_ + text);
}

bool PepperDriver::odometry_stale(Clock::time_point now) const {
  const Clock::time_point since = odom_arrival_.value_or(configured_at_);
  return seconds(now - since) > odom_timeout_s_;
}

Status PepperDriver::send(const Twist2D& command, double /*now*/) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!cmd_.is_open()) return {StatusCode::kFailedPrecondition, instance_ + ": send before configure"};
  const Clock::time_point now = Clock::now();
  drain_odometry(now);
  const double gap = last_send_ ? seconds(now - *last_send_) : 0.0;
  const double dt = last_send_ ? std::min(gap, plan_timeout_s_) : plan_timeout_s_;
  last_send_ = now;
  last_zero_.reset();
  // The watchdog stopped the base since the last command: say so once, then resume.
  const bool watchdog_fired = watchdog_stops_ > watchdog_stops_seen_;
  watchdog_stops_seen_ = watchdog_stops_;
  if (!sdk::finite(command)) {
    write(Twist2D{});
    moving_since_.reset();
    reflex_reported_ = false;
    return Status::invalid(instance_ + ": non-finite command (zero sent)");
  }
  if (!odom_arrival_ || odometry_stale(now)) {
    write(Twist2D{});
    moving_since_.reset();
    reflex_reported_ = false;
    char text[96];
    if (odom_arrival_) {
      std::snprintf(text, sizeof text, ": odometry stale (last %.2f s ago): zero sent", seconds(now - *odom_arrival_));
    } else {
      std::snprintf(text, sizeof text, ": no odometry yet: zero sent");
    }
    return {StatusCode::kDeadlineExceeded, instance_ + text};
  }
  const Twist2D out = sdk::approach_twist(last_sent_, command, limits_, dt);
  write(out);
  if (watchdog_fired) {
    char text[128];
    std::snprintf(text, sizeof text, ": watchdog: no command for %.2f s, zero was sent; resumed", gap);
    moving_since_.reset();
    return {StatusCode::kDeadlineExceeded, instance_ + text};
  }
  // Safety reflex: the base refuses to move although it is told to (ecosystem.md §5.1).
  const bool commanded = std::hypot(out.vx, out.vy) > 2.0 * still_speed_ || std::abs(out.omega) > 2.0 * still_turn_rate_;
  const bool still = std::hypot(latest_.velocity.vx, latest_.velocity.vy) < still_speed_ &&
                     std::abs(latest_.velocity.omega) < still_turn_rate_;
  if (!commanded || !still) {
    moving_since_.reset();
    reflex_reported_ = false;
    return refusals();
  }
  if (!moving_since_) moving_since_ = now;
  const double held = seconds(now - *moving_since_);
  if (held < reflex_time_s_) return refusals();
  if (!reflex_reported_) ++reflex_suspicions_;
  reflex_reported_ = true;
  char text[160];
  std::snprintf(text, sizeof text,
                ": suspected safety-reflex stop: commands non-zero for %.1f s while odometry stands still "
                "(something inside Pepper's 0.4 m security zone?)",
                held);
  return {StatusCode::kStalled, instance_ + text};
}

bool PepperDriver::read_state(RobotState& state) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!odom_.is_open()) return false;
  const Clock::time_point now = Clock::now();
  drain_odometry(now);
  if (!odom_arrival_ || odometry_stale(now)) return false;
  state = latest_;
  return true;
}

void PepperDriver::stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (cmd_.is_open()) write(Twist2D{});
  moving_since_.reset();
}

void PepperDriver::watchdog_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(watchdog_period_s_));
  while (!quit_) {
    wake_.wait_for(lock, period, [this] { return quit_; });
    if (quit_) break;
    const Clock::time_point now = Clock::now();
    drain_odometry(now);
    // Only once the planner has sent something: before that the base has no command to stop.
    if (!last_send_) continue;
    const bool no_plan = seconds(now - *last_send_) > plan_timeout_s_;
    if (!no_plan && !odometry_stale(now)) continue;
    const bool moving = last_sent_.vx != 0.0 || last_sent_.vy != 0.0 || last_sent_.omega != 0.0;
    if (moving) {
      ++watchdog_stops_;
      write(Twist2D{});
      last_zero_ = now;
    } else if (!last_zero_ || seconds(now - *last_zero_) >= zero_repeat_s_) {
      write(Twist2D{});
      last_zero_ = now;
    }
  }
}

std::int64_t PepperDriver::watchdog_stops() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return watchdog_stops_;
}
std::int64_t PepperDriver::reflex_suspicions() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return reflex_suspicions_;
}
std::int64_t PepperDriver::rejected_odometry() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rejected_odometry_;
}
Twist2D PepperDriver::last_sent() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_sent_;
}

}  // namespace hanav::plugins

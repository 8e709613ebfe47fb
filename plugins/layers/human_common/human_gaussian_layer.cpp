#include "layers/human_common/human_gaussian_layer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace hanav::plugins::layers {

bool any_human_assessed(std::span<const HumanTrack> humans) {
  return std::any_of(humans.begin(), humans.end(), [](const HumanTrack& h) { return h.state != HumanState::kUnknown; });
}

bool draws_human(const HumanTrack& human, bool any_assessed, const HumanSelection& selection) {
  // CoHAN `reset`: without states every human is drawn, whatever its twist.
  if (!any_assessed) return selection.draw_unassessed;
  if (human.state != HumanState::kStatic) return false;
  if (!selection.check_twist) return true;
  const double twist = std::abs(human.velocity.vx) + std::abs(human.velocity.vy) + std::abs(human.velocity.omega);
  return twist < selection.still_twist;  // false for a NaN twist
}

ParamSchema HumanGaussianLayer::schema(double default_amplitude) {
  ParamSchema schema;
  schema.add(ParamSpec::real("amplitude", default_amplitude)
                 .range(0.0, 254.0)
                 .doc("cost at the human's centre (A); 254 = lethal"));
  schema.add(ParamSpec::real("radius", 1.5)
                 .unit("m")
                 .range(0.0, 10.0)
                 .doc("half-side of the square drawn around a human and the cut-off radius; 0 draws nothing"));
  schema.add(ParamSpec::boolean("variance_is_radius", true)
                 .doc("use var = radius in the Gaussian as CoHAN does; false uses var = radius^2"));
  // CoHAN also tests the tracked twist against 1e-4, which only a noise-free tracker meets; here the
  // policy's kStatic mark (with its noise-aware thresholds) decides unless check_twist is on.
  schema.add(ParamSpec::boolean("check_twist", false)
                 .doc("also require |vx| + |vy| + |omega| < still_twist, as CoHAN does (for noise-free trackers)"));
  schema.add(ParamSpec::real("still_twist", 1e-4)
                 .range(0.0, 100.0)
                 .doc("with check_twist: a static human is drawn only if |vx| + |vy| + |omega| (m/s + rad/s) is below this"));
  schema.add(ParamSpec::boolean("draw_unassessed", true)
                 .doc("draw every human when no human has an assessed state (no mode policy)"));
  // hanav, not CoHAN: CoHAN's Gaussian peaks at 150 (< 253), so a global path could run through a
  // standing person; CoHAN's 0.6 m square of cost 255 (mission_spec.md §3.2.6) is no obstacle either.
  schema.add(ParamSpec::boolean("body", false)
                 .doc("cells within the human's radius + the robot's footprint radius get cost 253 (inscribed): "
                      "no path puts the robot's centre where its footprint would touch the human"));
  return schema;
}

Status HumanGaussianLayer::configure(const Params& params, PluginHost& host) {
  const double amplitude = params.real("amplitude");
  const double radius = params.real("radius");
  const double still_twist = params.real("still_twist");
  const std::string name(host.instance_name());
  if (!(amplitude >= 0.0 && amplitude <= 254.0)) return Status::invalid(name + ": amplitude must be in [0, 254]");
  if (!(radius >= 0.0 && radius <= 10.0)) return Status::invalid(name + ": radius must be in [0, 10] m");
  if (!(still_twist >= 0.0 && std::isfinite(still_twist))) {
    return Status::invalid(name + ": still_twist must be a finite number >= 0");
  }
  gaussian_ = HumanGaussian::make(amplitude, radius, params.boolean("variance_is_radius"));
  selection_ = {still_twist, params.boolean("draw_unassessed"), params.boolean("check_twist")};
  body_margin_ = -1.0;
  if (params.boolean("body")) {
    const double footprint = host.robot().footprint_radius;
    if (!(footprint >= 0.0 && std::isfinite(footprint))) {
      return Status::invalid(name + ": body needs the robot's footprint_radius, a finite number >= 0");
    }
    body_margin_ = footprint;
  }
  previous_ = WorldBounds{};
  return Status::ok();
}

Status HumanGaussianLayer::on_geometry(const GridGeometry& geometry) {
  if (!(geometry.resolution > 0.0) || !std::isfinite(geometry.origin_x) || !std::isfinite(geometry.origin_y)) {
    return Status::invalid("human layer: grid resolution must be > 0 and the origin finite");
  }
  geometry_ = geometry;
  has_geometry_ = true;
  return Status::ok();
}

bool HumanGaussianLayer::pose_usable(const Pose2D& pose) const {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y)) return false;
  return region_ != HumanGaussianRegion::kBehind || std::isfinite(pose.theta);
}

double HumanGaussianLayer::reach(const HumanTrack& human, const Pose2D& robot) const {
  return std::max(gaussian_.radius, body_radius(human, robot));
}

double HumanGaussianLayer::body_radius(const HumanTrack& human, const Pose2D& robot) const {
  if (body_margin_ < 0.0) return -1.0;
  // A radius that is not a number >= 0 counts as 0: the disc is then the footprint's alone.
  const double human_radius = human.radius >= 0.0 ? std::min(human.radius, kMaxBodyRadius) : 0.0;
  const double r = human_radius + body_margin_;
  // Already touching: no body, or the robot could not plan its way out (the planners refuse a start
  // cell of cost >= 253).
  if (planar_norm(robot.x - human.pose.x, robot.y - human.pose.y) <= r) return -1.0;
  return r;
}

bool HumanGaussianLayer::square_on_grid(const Pose2D& pose, double r, WorldBounds& square) const {
  const double grid_max_x = geometry_.origin_x + geometry_.size_x * geometry_.resolution;
  const double grid_max_y = geometry_.origin_y + geometry_.size_y * geometry_.resolution;
  square.min_x = std::max(pose.x - r, geometry_.origin_x);
  square.min_y = std::max(pose.y - r, geometry_.origin_y);
  square.max_x = std::min(pose.x + r, grid_max_x);
  square.max_y = std::min(pose.y + r, grid_max_y);
  return !square.empty();
}

void HumanGaussianLayer::update_bounds(const LayerContext& context, WorldBounds& bounds) {
  WorldBounds current;
  if (has_geometry_ && gaussian_.drawable() && context.world != nullptr) {
    const std::span<const HumanTrack> humans = context.world->humans;
    const bool assessed = any_human_assessed(humans);
    for (const HumanTrack& human : humans) {
      if (!pose_usable(human.pose) || !draws_human(human, assessed, selection_)) continue;
      WorldBounds square;
      if (!square_on_grid(human.pose, reach(human, context.world->robot.pose), square)) continue;
      current.include(square.min_x, square.min_y);
      current.include(square.max_x, square.max_y);
    }
  }
  // Last cycle's squares are redrawn too: the host clears them, the other layers rewrite them.
  if (!previous_.empty()) {
    bounds.include(previous_.min_x, previous_.min_y);
    bounds.include(previous_.max_x, previous_.max_y);
  }
  if (!current.empty()) {
    bounds.include(current.min_x, current.min_y);
    bounds.include(current.max_x, current.max_y);
  }
  previous_ = current;
}

void HumanGaussianLayer::update_costs(const LayerContext& context, Costmap& master, const CellBounds& window) {
  if (context.world == nullptr || !gaussian_.drawable() || !(master.resolution() > 0.0)) return;
  const CellBounds clip{std::max(window.min_x, 0), std::max(window.min_y, 0),
                        std::min(window.max_x, static_cast<int>(master.size_x())),
                        std::min(window.max_y, static_cast<int>(master.size_y()))};
  if (clip.empty()) return;
  const std::span<const HumanTrack> humans = context.world->humans;
  const bool assessed = any_human_assessed(humans);
  for (const HumanTrack& human : humans) {
    if (pose_usable(human.pose) && draws_human(human, assessed, selection_)) {
      draw(human, context.world->robot.pose, master, clip);
    }
  }
}

void HumanGaussianLayer::draw(const HumanTrack& human, const Pose2D& robot, Costmap& master,
                              const CellBounds& clip) const {
  const Pose2D& pose = human.pose;
  const GridGeometry& g = master.geometry();
  const double res = g.resolution;
  const double r = reach(human, robot);
  const double body = body_radius(human, robot);
  // Cells whose centre origin + (i + 0.5)·res lies in [c − r, c + r], clamped in floating point
  // before the conversion so that a far-away human cannot overflow an int.
  const auto first_cell = [&](double centre, double origin, int lo, int hi) {
    return static_cast<int>(std::clamp(std::ceil((centre - r - origin) / res - 0.5), double(lo), double(hi)));
  };
  const auto end_cell = [&](double centre, double origin, int lo, int hi) {
    return static_cast<int>(std::clamp(std::floor((centre + r - origin) / res - 0.5) + 1.0, double(lo), double(hi)));
  };
  const int x0 = first_cell(pose.x, g.origin_x, clip.min_x, clip.max_x);
  const int x1 = end_cell(pose.x, g.origin_x, clip.min_x, clip.max_x);
  const int y0 = first_cell(pose.y, g.origin_y, clip.min_y, clip.max_y);
  const int y1 = end_cell(pose.y, g.origin_y, clip.min_y, clip.max_y);
  const bool behind_only = region_ == HumanGaussianRegion::kBehind;
  const double heading_x = behind_only ? std::cos(pose.theta) : 0.0;
  const double heading_y = behind_only ? std::sin(pose.theta) : 0.0;
  std::uint8_t* cells = master.cells().data();
  for (int my = y0; my < y1; ++my) {
    const double dy = g.origin_y + (my + 0.5) * res - pose.y;
    std::uint8_t* row = cells + static_cast<std::size_t>(my) * g.size_x;
    for (int mx = x0; mx < x1; ++mx) {
      std::uint8_t& cell = row[mx];
      if (cell == cost::kUnknown) continue;
      const double dx = g.origin_x + (mx + 0.5) * res - pose.x;
      const double d = planar_norm(dx, dy);
      if (d <= body && cell < cost::kInscribed) cell = cost::kInscribed;
      // HumanVisibilityLayer: only the half-plane behind the human.
      if (behind_only && heading_x * dx + heading_y * dy > 0.0) continue;
      std::uint8_t c = 0;
      if (gaussian_.cost_at(d, c) && c > cell) cell = c;
    }
  }
}

}  // namespace hanav::plugins::layers

#include "framework/optim/human_bands.hpp"

#include <algorithm>
#include <cmath>

namespace hanav::framework::optim {

namespace {

bool finite(const HumanTrack& h) {
  return std::isfinite(h.pose.x) && std::isfinite(h.pose.y) && std::isfinite(h.pose.theta) &&
         std::isfinite(h.velocity.vx) && std::isfinite(h.velocity.vy) && std::isfinite(h.velocity.omega) &&
         std::isfinite(h.radius) && h.radius >= 0.0;
}

bool finite(const TimedPath& path) {
  for (const TimedPose& p : path)
    if (!std::isfinite(p.pose.x) || !std::isfinite(p.pose.y) || !std::isfinite(p.pose.theta) || !std::isfinite(p.t)) return false;
  return true;
}

// The band as a timed path (t from its first knot).
void band_as_path(const Band& band, TimedPath& out) {
  out.clear();
  double t = 0.0;
  for (const Knot& k : band) {
    out.push_back({{k.x, k.y, k.theta}, {}, t});
    t += k.dt;
  }
}

}  // namespace

Pose2D pose_at(const TimedPath& path, double t) {
  if (path.empty()) return {};
  if (t <= path.front().t) return path.front().pose;
  if (t >= path.back().t) return path.back().pose;
  const auto next = std::upper_bound(path.begin(), path.end(), t, [](double v, const TimedPose& p) { return v < p.t; });
  const TimedPose& b = *next;
  const TimedPose& a = *(next - 1);
  const double span = b.t - a.t;
  const double s = span > 0.0 ? (t - a.t) / span : 1.0;
  return {a.pose.x + s * (b.pose.x - a.pose.x), a.pose.y + s * (b.pose.y - a.pose.y),
          normalize_angle(a.pose.theta + s * normalize_angle(b.pose.theta - a.pose.theta))};
}

void HumanBands::select(const WorldSnapshot& world, const std::vector<int>* requested,
                        std::vector<const HumanTrack*>& out) const {
  out.clear();
  // Valid tracks only, each id once (the first report wins).
  const auto usable = [&](const HumanTrack& h) {
    if (!finite(h)) return false;
    for (const HumanTrack& other : world.humans) {
      if (&other == &h) return true;
      if (other.id == h.id) return false;
    }
    return true;
  };
  if (requested != nullptr) {
    for (const int id : *requested) {
      if (static_cast<int>(out.size()) >= kMaxHumanBands) break;
      for (const HumanTrack& h : world.humans) {
        if (h.id == id && usable(h)) {
          if (std::find(out.begin(), out.end(), &h) == out.end()) out.push_back(&h);
          break;
        }
      }
    }
    return;
  }
  const Pose2D& r = world.robot.pose;
  const double c = std::cos(r.theta), s = std::sin(r.theta);
  std::vector<std::pair<double, const HumanTrack*>> candidates;
  for (const HumanTrack& h : world.humans) {
    if (!usable(h)) continue;
    const double dx = h.pose.x - r.x, dy = h.pose.y - r.y;
    const double d = planar_norm(dx, dy);
    if (d > settings_.radius) continue;
    if (settings_.front_only && c * dx + s * dy <= 0.0) continue;
    candidates.emplace_back(d, &h);
  }
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && a.second->id < b.second->id);
  });
  const int n = std::min({static_cast<int>(candidates.size()), settings_.max_bands, kMaxHumanBands});
  for (int i = 0; i < n; ++i) out.push_back(candidates[static_cast<std::size_t>(i)].second);
}

void HumanBands::initialise(const HumanTrack& h, const TimedPath& prediction, const Band& robot_band, double now,
                            State& s) {
  // Warm start: the last optimised band, advanced by the elapsed time, unless the human jumped away
  // from where it expected them; beyond its end (and for a new band) the prediction.
  TimedPath& previous = previous_;
  previous.clear();
  double elapsed = 0.0;
  bool warm = false;
  if (s.band.size() >= 2) {
    band_as_path(s.band, previous);
    elapsed = now - s.time;
    const Pose2D expected = pose_at(previous, elapsed);
    warm = elapsed >= 0.0 && planar_norm(expected.x - h.pose.x, expected.y - h.pose.y) <= settings_.jump_distance;
  }
  const double warm_until = warm ? previous.back().t - elapsed : -1.0;
  // The band covers the robot's knots up to the end of the prediction (where nothing is known of the
  // human any more, there is nothing to pair), at least two knots.
  std::size_t n = 1;
  double horizon = 0.0;
  while (n < robot_band.size() && horizon + robot_band[n - 1].dt <= prediction.back().t + 1e-9) horizon += robot_band[n++ - 1].dt;
  n = std::max<std::size_t>(n, 2);
  s.band.resize(n);
  double t = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Pose2D p = t <= warm_until ? pose_at(previous, elapsed + t) : pose_at(prediction, t);
    s.band[i] = {p.x, p.y, p.theta, i + 1 < n ? robot_band[i].dt : 0.0};
    t += robot_band[i].dt;
  }
  s.band.front() = {h.pose.x, h.pose.y, h.pose.theta, n > 1 ? robot_band.front().dt : 0.0};
  s.time = now;
}

void HumanBands::update(const WorldSnapshot& world, const std::vector<int>* requested,
                        std::span<const HumanPrediction> predictions, const Band& robot_band) {
  active_.clear();
  problem_.clear();
  banded_.clear();
  if (settings_.max_bands <= 0 && requested == nullptr) {
    state_.clear();
    return;
  }
  for (auto& [id, s] : state_) s.seen = false;
  select(world, requested, selected_);
  for (const HumanTrack& h : world.humans) {
    if (!finite(h)) continue;
    State& s = state_[h.id];
    if (s.seen) continue;  // a repeated id: its first report counts
    s.seen = true;
    s.speeds.push_back(planar_norm(h.velocity.vx, h.velocity.vy));
    if (static_cast<int>(s.speeds.size()) > std::max(1, settings_.nominal_samples)) s.speeds.erase(s.speeds.begin());
  }
  std::erase_if(state_, [](const auto& entry) { return !entry.second.seen; });  // humans that left: bands dropped
  if (robot_band.size() < 2) return;
  for (const HumanTrack* h : selected_) {
    const auto p = std::find_if(predictions.begin(), predictions.end(),
                                [&](const HumanPrediction& pr) { return pr.human_id == h->id; });
    if (p == predictions.end() || p->path.empty() || !finite(p->path)) continue;  // no band without a prediction
    State& s = state_[h->id];
    initialise(*h, p->path, robot_band, world.time, s);
    active_.push_back({h, &p->path});
  }
  // Bands whose human is tracked but not selected are dropped too (rebuilt from the prediction if
  // they come back).
  for (auto& [id, s] : state_) {
    const int human = id;
    if (std::none_of(active_.begin(), active_.end(), [&](const Active& a) { return a.track->id == human; })) s.band.clear();
  }
  for (const Active& a : active_) {
    const HumanTrack& h = *a.track;
    State& s = state_[h.id];
    double speed = 0.0;
    for (const double v : s.speeds) speed += v;
    speed /= static_cast<double>(std::max<std::size_t>(1, s.speeds.size()));
    problem_.push_back({&s.band, h.id, h.radius, settings_.free_goal});
    banded_.push_back({h.id, h.radius, s.band, a.prediction, h.velocity, speed, h.state});
  }
}

void HumanBands::resize(const ResizeOptions& options) {
  for (std::size_t i = 0; i < problem_.size(); ++i) {
    auto_resize(*problem_[i].knots, options);
    banded_[i].band = *problem_[i].knots;  // the vector may have moved
  }
}

void HumanBands::trajectories(std::vector<HumanPrediction>& out) const {
  out.resize(problem_.size());
  for (std::size_t i = 0; i < problem_.size(); ++i) {
    out[i].human_id = problem_[i].human_id;
    band_as_path(*problem_[i].knots, out[i].path);
  }
}

}  // namespace hanav::framework::optim

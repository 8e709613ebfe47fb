#include "replay_human.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "hanav/sdk/eth_ucy.hpp"

namespace hanav::plugins {

ParamSchema ReplayHuman::schema() {
  ParamSchema schema;
  schema.add(ParamSpec::required("file", ParamType::kPath)
                 .doc("ETH/UCY pedestrian file: rows 'frame person_id x y' (x, y in metres)"));
  schema.add(ParamSpec::required("person_id", ParamType::kInt)
                 .range(0.0, 1e9)
                 .doc("the person of the file this human follows"));
  schema.add(ParamSpec::real("frame_period", 0.04)
                 .unit("s")
                 .range(1e-6, 3600.0)
                 .doc("seconds per frame number (ETH/UCY: 0.4 s between frames numbered 10 apart)"));
  schema.add(ParamSpec::integer("start_frame", 0).at_least(0.0).doc("the frame shown at simulated time 0"));
  schema.add(
      ParamSpec::real_list("translate", {0.0, 0.0}).unit("m").doc("[x, y] added to every position after the rotation"));
  schema.add(ParamSpec::real("rotate", 0.0)
                 .unit("rad")
                 .doc("rotation of the file's positions about the origin, before the translation"));
  return schema;
}

Status ReplayHuman::configure(const Params& params, PluginHost& /*host*/) {
  const std::string& file = params.string("file");
  const std::int64_t person = params.integer("person_id");
  const std::string who = "replay: person " + std::to_string(person) + " of " + file;
  const double frame_period = params.real("frame_period");
  const std::int64_t start_frame = params.integer("start_frame");
  const std::vector<double>& translate = params.real_list("translate");
  const double rotate = params.real("rotate");
  if (!std::isfinite(frame_period) || frame_period <= 0.0) return Status::invalid(who + ": frame_period must be > 0 s");
  if (translate.size() != 2 || !std::isfinite(translate[0]) || !std::isfinite(translate[1]))
    return Status::invalid(who + ": translate must be two finite numbers [x, y]");
  if (!std::isfinite(rotate)) return Status::invalid(who + ": rotate must be finite");
  if (person < 0 || person > std::numeric_limits<int>::max())
    return Status::invalid(who + ": person_id must be a non-negative int");

  sdk::PedestrianTable table;
  if (Status s = sdk::load_eth_ucy(file, table); !s) return {s.code(), who + ": " + s.message()};
  const auto track = table.tracks.find(static_cast<int>(person));
  if (track == table.tracks.end())
    return Status::not_found(who + ": the file has no rows of this person (it has " +
                             std::to_string(table.tracks.size()) + " persons)");

  const double c = std::cos(rotate);
  const double s = std::sin(rotate);
  samples_.clear();
  samples_.reserve(track->second.size());
  for (const sdk::PedestrianRow& row : track->second) {
    Sample sample;
    sample.t = (row.frame - static_cast<double>(start_frame)) * frame_period;
    sample.position = {c * row.x - s * row.y + translate[0], s * row.x + c * row.y + translate[1]};
    samples_.push_back(sample);
  }
  reset_done_ = false;
  return Status::ok();
}

Status ReplayHuman::reset(const HumanAgent& agent, std::uint64_t /*seed*/) {
  if (samples_.empty())
    return {StatusCode::kFailedPrecondition, "replay: human " + std::to_string(agent.id) + ": reset before configure"};
  cursor_ = 0;
  heading_ = std::isfinite(agent.start.theta) ? normalize_angle(agent.start.theta) : 0.0;
  finished_ = false;
  reset_done_ = true;
  return Status::ok();
}

std::size_t ReplayHuman::segment_at(double t) {
  if (cursor_ + 1 >= samples_.size() || samples_[cursor_].t > t) {
    // Time went backwards (or the cursor is invalid): find the segment again.
    const auto after = std::upper_bound(samples_.begin(), samples_.end(), t,
                                        [](double time, const Sample& sample) { return time < sample.t; });
    cursor_ = static_cast<std::size_t>(after - samples_.begin()) - 1;
  }
  while (samples_[cursor_ + 1].t <= t) ++cursor_;
  return cursor_;
}

void ReplayHuman::set_heading_of(std::size_t segment) {
  const Point2D& a = samples_[segment].position;
  const Point2D& b = samples_[segment + 1].position;
  if (planar_norm(b.x - a.x, b.y - a.y) > 0.0) heading_ = std::atan2(b.y - a.y, b.x - a.x);
}

bool ReplayHuman::step(const HumanWorldView& world, double dt, HumanTrack& self) {
  if (!reset_done_ || !std::isfinite(dt) || dt < 0.0 || !std::isfinite(world.time)) return false;
  const double t = world.time + dt;
  const double heading_before = heading_;
  self.velocity = Twist2D{};
  Point2D position;
  if (t >= samples_.back().t) {
    position = samples_.back().position;
    // The last walking direction: the last segment that moves.
    for (std::size_t k = samples_.size() - 1; k > 0; --k) {
      const Point2D& a = samples_[k - 1].position;
      if (planar_norm(position.x - a.x, position.y - a.y) > 0.0) {
        set_heading_of(k - 1);
        break;
      }
    }
    finished_ = true;
  } else if (t <= samples_.front().t) {
    position = samples_.front().position;
  } else {
    const std::size_t k = segment_at(t);
    const Sample& a = samples_[k];
    const Sample& b = samples_[k + 1];
    const double span = b.t - a.t;
    const double f = (t - a.t) / span;
    position = {a.position.x + f * (b.position.x - a.position.x), a.position.y + f * (b.position.y - a.position.y)};
    self.velocity.vx = (b.position.x - a.position.x) / span;
    self.velocity.vy = (b.position.y - a.position.y) / span;
    set_heading_of(k);
  }
  self.pose = {position.x, position.y, heading_};
  if (dt > 0.0) self.velocity.omega = normalize_angle(heading_ - heading_before) / dt;
  return true;
}

}  // namespace hanav::plugins

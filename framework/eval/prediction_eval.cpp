#include "framework/eval/prediction_eval.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

namespace hanav::framework::eval {

SceneGoals::SceneGoals(const sdk::PedestrianTable& table, const PredictionProtocol& protocol)
    : radius_(protocol.goal_cluster_m), min_support_(protocol.goal_min_support) {
  for (const auto& [id, rows] : table.tracks) {
    if (rows.empty()) continue;
    events_.push_back({rows.front().frame, {rows.front().x, rows.front().y}});
    events_.push_back({rows.back().frame, {rows.back().x, rows.back().y}});
  }
  std::stable_sort(events_.begin(), events_.end(), [](const Event& a, const Event& b) { return a.frame < b.frame; });
}

const std::vector<Point2D>& SceneGoals::at(double frame) {
  bool changed = false;
  for (; next_ < events_.size() && events_[next_].frame <= frame; ++next_, changed = true) {
    const Point2D p = events_[next_].p;
    auto c = std::find_if(clusters_.begin(), clusters_.end(), [&](const Cluster& k) {
      return distance(Point2D{k.sum.x / k.count, k.sum.y / k.count}, p) <= radius_;
    });
    if (c == clusters_.end()) {
      clusters_.push_back({p, 1});
    } else {
      c->sum.x += p.x;
      c->sum.y += p.y;
      ++c->count;
    }
  }
  if (changed) {
    goals_.clear();
    for (const Cluster& k : clusters_)
      if (k.count >= min_support_) goals_.push_back({k.sum.x / k.count, k.sum.y / k.count});
  }
  return goals_;
}

double frame_step(const sdk::PedestrianTable& table) {
  std::map<double, long> counts;
  for (const auto& [id, rows] : table.tracks)
    for (std::size_t i = 1; i < rows.size(); ++i) ++counts[rows[i].frame - rows[i - 1].frame];
  double best = 0.0;
  long most = 0;
  for (const auto& [d, n] : counts)
    if (d > 0.0 && n > most) best = d, most = n;
  return best;
}

Point2D position_at(const TimedPath& path, double t) {
  if (path.empty()) return {};
  if (t <= path.front().t) return {path.front().pose.x, path.front().pose.y};
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (t > path[i].t) continue;
    const TimedPose& a = path[i - 1];
    const TimedPose& b = path[i];
    const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
    return {a.pose.x + f * (b.pose.x - a.pose.x), a.pose.y + f * (b.pose.y - a.pose.y)};
  }
  return {path.back().pose.x, path.back().pose.y};
}

namespace {

struct Window {
  int human = 0;
  const sdk::PedestrianRow* rows = nullptr;  // observed + predicted rows, consecutive
};

}  // namespace

Status evaluate_predictor(const sdk::PedestrianTable& table, Predictor& predictor, const PredictionProtocol& protocol,
                          PredictorScore& score) {
  const double step = frame_step(table);
  if (!(step > 0.0)) return Status::invalid("no person is seen in two frames: no window to evaluate");
  const int length = protocol.observed + protocol.predicted;
  // Windows by observation-end frame ("now"), in time order.
  std::map<double, std::vector<Window>> by_now;
  for (const auto& [id, rows] : table.tracks) {
    for (std::size_t s = 0; s + static_cast<std::size_t>(length) <= rows.size(); ++s) {
      bool consecutive = true;
      for (int k = 1; k < length && consecutive; ++k)
        consecutive = std::abs(rows[s + k].frame - rows[s + k - 1].frame - step) < 1e-6 * step;
      if (consecutive) by_now[rows[s + protocol.observed - 1].frame].push_back({id, &rows[s]});
    }
  }
  long total = 0;
  for (const auto& [now, windows] : by_now) total += static_cast<long>(windows.size());
  if (total == 0) return Status::invalid(fmt::format("no person is present in {} consecutive samples", length));
  const long sample_stride = std::max(1L, total / std::max(1, protocol.sample_windows));

  SceneGoals goals(table, protocol);
  WorldSnapshot world;
  std::vector<int> ids;
  std::vector<std::vector<HumanTrack>> histories;
  std::vector<TrackHistory> history_view;
  std::vector<HumanPrediction> out;
  std::vector<GoalBelief> beliefs;
  double ade_sum = 0.0, fde_sum = 0.0, predict_ms = 0.0;
  long index = 0;
  score.windows = 0;
  score.empty = 0;
  score.samples.clear();
  const double dt = protocol.sample_period_s;
  const int obs = protocol.observed;
  for (const auto& [now, windows] : by_now) {
    world.time = now / step * dt;
    world.humans.clear();
    world.intents.resize(windows.size());
    world.candidate_goals = goals.at(now);
    ids.clear();
    histories.resize(windows.size());
    history_view.clear();
    for (std::size_t w = 0; w < windows.size(); ++w) {
      const sdk::PedestrianRow* r = windows[w].rows;
      histories[w].clear();
      for (int k = 0; k < obs; ++k) {
        HumanTrack h;
        h.id = windows[w].human;
        h.pose = {r[k].x, r[k].y, 0.0};
        if (k > 0) {
          h.velocity = {(r[k].x - r[k - 1].x) / dt, (r[k].y - r[k - 1].y) / dt, 0.0};
          h.pose.theta = std::atan2(h.velocity.vy, h.velocity.vx);
        }
        h.stamp = r[k].frame / step * dt;
        histories[w].push_back(h);
      }
      world.humans.push_back(histories[w].back());
      ids.push_back(windows[w].human);
      // The recorded future as the human's intent: what the `external` predictor follows (an
      // oracle of the path, timed at the tracked speed); no other predictor reads intents.
      HumanIntent& intent = world.intents[w];
      intent.human_id = windows[w].human;
      intent.waypoints.clear();
      for (int k = 1; k <= protocol.predicted; ++k) intent.waypoints.push_back({r[obs - 1 + k].x, r[obs - 1 + k].y});
      intent.goal.reset();
      intent.speed = 0.0;
    }
    for (std::size_t w = 0; w < windows.size(); ++w) history_view.push_back({ids[w], histories[w]});
    PredictionRequest request;
    request.world = &world;
    request.human_ids = ids;
    request.horizon_s = protocol.predicted * dt;
    request.dt_s = dt;
    request.history = history_view;
    beliefs.clear();
    request.beliefs = &beliefs;
    const auto t0 = std::chrono::steady_clock::now();
    (void)predictor.predict(request, out);  // per-human failures show as empty paths
    predict_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    for (std::size_t w = 0; w < windows.size(); ++w, ++index) {
      const sdk::PedestrianRow* r = windows[w].rows;
      const bool have = w < out.size() && out[w].human_id == ids[w] && !out[w].path.empty();
      if (!have) ++score.empty;
      double sum = 0.0, last = 0.0;
      PredictionSample sample;
      const bool keep = index % sample_stride == 0 && static_cast<int>(score.samples.size()) < protocol.sample_windows;
      for (int k = 1; k <= protocol.predicted; ++k) {
        const Point2D p = have ? position_at(out[w].path, k * dt) : Point2D{r[obs - 1].x, r[obs - 1].y};
        const sdk::PedestrianRow& truth = r[obs - 1 + k];
        last = distance(p, Point2D{truth.x, truth.y});
        sum += last;
        if (keep) sample.predicted.push_back(p), sample.truth.push_back({truth.x, truth.y});
      }
      ade_sum += sum / protocol.predicted;
      fde_sum += last;
      ++score.windows;
      if (keep) {
        sample.human = ids[w];
        for (int k = 0; k < obs; ++k) sample.observed.push_back({r[k].x, r[k].y});
        score.samples.push_back(std::move(sample));
      }
    }
  }
  score.ade_m = ade_sum / static_cast<double>(score.windows);
  score.fde_m = fde_sum / static_cast<double>(score.windows);
  score.ms_per_prediction = predict_ms / static_cast<double>(score.windows);
  return Status::ok();
}

}  // namespace hanav::framework::eval

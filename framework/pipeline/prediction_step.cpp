#include "framework/pipeline/prediction_step.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "framework/plugin_host/guard.hpp"

namespace hanav::framework {

namespace {

bool finite_path(const std::vector<TimedPose>& path) {
  return std::all_of(path.begin(), path.end(), [](const TimedPose& p) {
    return std::isfinite(p.pose.x) && std::isfinite(p.pose.y) && std::isfinite(p.pose.theta) && std::isfinite(p.t);
  });
}

}  // namespace

void HistoryBuffer::record(const WorldSnapshot& world) {
  for (const HumanTrack& h : world.humans) {
    std::vector<HumanTrack>& s = samples_[h.id];
    if (!s.empty() && h.stamp < s.back().stamp) s.clear();  // time went back (a new episode): start afresh
    if (s.empty() || h.stamp > s.back().stamp) s.push_back(h);
    else s.back() = h;  // the same observation again: keep the latest values
    const double oldest = s.back().stamp - span_s_;
    const auto keep = std::find_if(s.begin(), s.end(), [&](const HumanTrack& x) { return x.stamp >= oldest - 1e-9; });
    s.erase(s.begin(), keep);
  }
  for (auto it = samples_.begin(); it != samples_.end();) {
    const bool seen = std::any_of(world.humans.begin(), world.humans.end(), [&](const HumanTrack& h) { return h.id == it->first; });
    if (!seen && (it->second.empty() || world.time - it->second.back().stamp > span_s_)) it = samples_.erase(it);
    else ++it;
  }
  view_.clear();
  for (const HumanTrack& h : world.humans) {
    const std::vector<HumanTrack>& s = samples_.at(h.id);
    view_.push_back({h.id, std::span<const HumanTrack>(s)});
  }
}

PredictionStep::PredictionStep(PredictorSet* set, std::string default_id)
    : set_(set), default_id_(std::move(default_id)), history_(set != nullptr ? set->history_s : 4.0) {}

PredictionStep::Group* PredictionStep::group_for(const std::string& id) {
  Predictor* p = id.empty() ? set_->fallback() : set_->find(id);
  if (p == nullptr) return nullptr;
  for (Group& g : groups_)
    if (g.predictor == p) return &g;
  groups_.push_back({id.empty() ? set_->default_id : id, p, {}, {}, {}});
  return &groups_.back();
}

Status PredictionStep::run(const WorldSnapshot& world, std::span<const PredictorAssignment> assignments,
                           const PredictionContext& context) {
  history_.record(world);
  beliefs_.clear();
  if (set_ == nullptr || world.humans.empty()) {
    predictions_.clear();
    return Status::ok();
  }
  for (Group& g : groups_) g.ids.clear(), g.slots.clear();
  // Not cleared: predictors reuse their output paths' storage, and so does predictions_.
  predictions_.resize(world.humans.size());
  Status first = Status::ok();
  for (std::size_t i = 0; i < world.humans.size(); ++i) {
    const int id = world.humans[i].id;
    predictions_[i].human_id = id;
    predictions_[i].path.clear();
    const auto a = std::find_if(assignments.begin(), assignments.end(), [&](const PredictorAssignment& x) { return x.human_id == id; });
    const std::string& name = a != assignments.end() ? a->predictor : default_id_;
    Group* g = group_for(name);
    if (g == nullptr) {
      if (first) first = Status::not_found(fmt::format("human {}: no predictor instance '{}' in the predictors node", id, name));
      continue;
    }
    g->ids.push_back(id);
    g->slots.push_back(i);
  }
  Status fault = Status::ok();
  for (Group& g : groups_) {
    if (g.ids.empty()) continue;
    PredictionRequest request;
    request.world = &world;
    request.human_ids = g.ids;
    request.costmap = context.costmap;
    request.planner = context.planner;
    request.robot_plan = context.robot_plan;
    request.horizon_s = set_->horizon_s;
    request.dt_s = set_->dt_s;
    request.history = history_.view();
    request.beliefs = &beliefs_;
    const Status s = guarded(g.id, [&] { return g.predictor->predict(request, g.out); });
    if (s.code() == StatusCode::kInternal) {
      // It threw: what it left in its output is not a prediction. A fault, not a human it cannot serve.
      if (fault) fault = Status::internal(fmt::format("predictor '{}': {}", g.id, s.message()));
      continue;
    }
    if (!s && first) first = Status(s.code(), fmt::format("predictor '{}': {}", g.id, s.message()));
    for (std::size_t k = 0; k < g.ids.size() && k < g.out.size(); ++k) {
      if (g.out[k].human_id != g.ids[k]) continue;  // a predictor that broke the order: ignored
      if (!finite_path(g.out[k].path)) {
        if (fault) {
          fault = Status::internal(
              fmt::format("predictor '{}': the prediction of human {} is not finite (NaN or infinity)", g.id, g.ids[k]));
        }
        continue;
      }
      predictions_[g.slots[k]].path.assign(g.out[k].path.begin(), g.out[k].path.end());
    }
  }
  return fault ? first : fault;
}

}  // namespace hanav::framework

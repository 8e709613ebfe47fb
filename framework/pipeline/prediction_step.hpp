// The predict step of the control cycle (ARCHITECTURE.md §6): keeps every tracked human's recent
// observations and runs the pipeline's predictors on them, each human with the predictor the mode
// policy assigned to it, else the band planner node's default (`predictor`), else the predictors
// node's `default`, else its first instance.
//
// Each predictor used this cycle is called once with all of its humans; the predictions are
// returned in the order of the world's tracks. A predictor that fails for a human leaves that
// human's path empty (and so no band); the others go on. A predictor that throws or predicts NaN
// or infinity is a fault (kInternal, naming it): its output is dropped and the runner fails the
// cycle (a zero command), since planning as if its humans stood nowhere is not safe. The goal
// posteriors that goal-inferring predictors append are collected for the cycle's output.
#pragma once

#include <map>
#include <span>
#include <string>
#include <vector>

#include "framework/pipeline/pipeline.hpp"
#include "hanav/world.hpp"

namespace hanav::framework {

// Recent observations per human id: a sample is appended when its stamp is newer than the last
// one; samples older than `span_s` before the newest are dropped, and a human unseen for `span_s`
// is forgotten.
class HistoryBuffer {
 public:
  explicit HistoryBuffer(double span_s) : span_s_(span_s) {}
  void record(const WorldSnapshot& world);
  // One entry per human of the last recorded world, in the world's order.
  [[nodiscard]] std::span<const hanav::TrackHistory> view() const { return view_; }

 private:
  double span_s_;
  std::map<int, std::vector<HumanTrack>> samples_;
  std::vector<hanav::TrackHistory> view_;
};

struct PredictionContext {
  const Costmap* costmap = nullptr;      // the global planner's costmap (human paths are planned on it)
  GlobalPlanner* planner = nullptr;
  const TimedPath* robot_plan = nullptr;
};

class PredictionStep {
 public:
  // `set` may be null (no predictors node: nothing is predicted). `default_id` names the instance
  // used for humans without an assignment (empty: the set's default).
  PredictionStep(PredictorSet* set, std::string default_id);

  // Records the world's tracks, then predicts every tracked human. Returns the first fault
  // (kInternal), else the first failure of a predictor (naming it), else ok; the predictions are
  // valid either way (a faulty predictor's humans have empty paths).
  Status run(const WorldSnapshot& world, std::span<const PredictorAssignment> assignments, const PredictionContext& context);

  [[nodiscard]] const std::vector<HumanPrediction>& predictions() const { return predictions_; }
  [[nodiscard]] const std::vector<GoalBelief>& beliefs() const { return beliefs_; }
  [[nodiscard]] std::span<const hanav::TrackHistory> history() const { return history_.view(); }

 private:
  struct Group {
    std::string id;
    Predictor* predictor = nullptr;
    std::vector<int> ids;
    std::vector<std::size_t> slots;  // index in predictions_ of each id
    std::vector<HumanPrediction> out;
  };
  Group* group_for(const std::string& id);

  PredictorSet* set_;
  std::string default_id_;
  HistoryBuffer history_;
  std::vector<Group> groups_;
  std::vector<HumanPrediction> predictions_;
  std::vector<GoalBelief> beliefs_;
};

}  // namespace hanav::framework

#pragma once
// The paper's navigator (section 4): every T_period it clusters the sheep it
// observes (DBSCAN), picks the target cluster and the mode (guidance or
// collection), generates motion candidates under its caps, predicts each on
// its internal model of the sheep and chooses by the weighted critics J.
// Between replans it follows the chosen candidate's acceleration schedule.
#include <memory>

#include "controllers/dwa/planner.hpp"
#include "controllers/navigator.hpp"
#include "controllers/target_selection.hpp"

namespace skyherd {

// The internal model's prediction step, horizon, caps and feasibility limits
// of a scenario's navigator.dwa block.
RolloutConfig rollout_config(const Scenario& s);

class DwaNavigator : public Navigator {
 public:
  explicit DwaNavigator(const Scenario& s);
  const char* name() const override { return "dwa"; }
  Vec3 act(const NavigatorObservation& obs) override;

  const Planner& planner() const { return planner_; }
  // The sheep model type its rollouts predict with (navigator.internal_model).
  SheepModelType internal_model() const { return internal_model_; }

 private:
  void replan(const NavigatorObservation& obs);
  PlanContext plan_context(const NavigatorObservation& obs, const TargetSelection& sel,
                           const PredictionStart& start, const std::vector<int>& order) const;
  PredictionStart prediction_start(const NavigatorObservation& obs, std::vector<int>* order) const;
  Vec3 search(const NavigatorObservation& obs) const;
  void explain(const NavigatorObservation& obs, std::shared_ptr<const Plan> plan);

  DwaParams prm_;
  SheepModelType internal_model_;
  MotionLimits limits_;
  double dt_s_;
  double tau_s_;  // navigator.tau: the brake candidate's and the search flight's tracking law
  double r_safe_m_;
  double sheep_v_max_hor_mps_;
  double sensing_radius_m_;
  double horizon_s_;  // T_pred as rolled out: whole prediction steps
  std::int64_t period_steps_;
  TargetSelector selector_;
  Planner planner_;
  Candidate current_;
  std::int64_t plan_step_ = -1;  // step of the last replan
  bool has_plan_ = false;
  bool explained_ = false;
  Vec3 last_seen_centroid_m_ = Vec3::Zero();
  bool seen_any_ = false;
};

}  // namespace skyherd

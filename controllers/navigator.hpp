#pragma once
// The navigator interface: from what the navigator observes and the goal, an
// acceleration within its caps (eq. (obs): a_d = pi_d(p_d, v_d, O_d, p_goal)).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/scenario.hpp"
#include "core/vec.hpp"

namespace skyherd {

// The navigator's observation O_d at one step, plus the goal it knows.
struct NavigatorObservation {
  std::int64_t step = 0;
  double t_s = 0;
  Vec3 p_m = Vec3::Zero();
  Vec3 v_mps = Vec3::Zero();
  std::vector<int> sheep_ids;   // observed sheep, increasing index
  std::vector<Vec3> sheep_p_m;  // parallel to sheep_ids
  std::vector<Vec3> sheep_v_mps;
  Vec3 goal_m = Vec3::Zero();
  double goal_radius_m = 0;
};

struct Plan;
struct Candidate;

// A replan written out in full when the user asks (explain.json): the plan
// with every candidate's scores, and what the scores mean.
struct PlanExplanation {
  std::int64_t step = 0;
  double t_s = 0;
  std::string mode;
  std::string mode_detail;
  std::vector<std::string> critic_names;
  std::vector<double> critic_weights;
  std::vector<Candidate> candidates;
  std::shared_ptr<const Plan> plan;
};

// What a navigator reports about its last decision, for events and rendering.
struct NavigatorStatus {
  std::string mode = "none";        // e.g. drive, collect, hold, idle, guidance, collection
  std::string mode_detail;          // free text for events.csv (cluster sizes, ...)
  std::vector<int> observed_ids;    // the sheep the labels below refer to
  std::vector<int> cluster_of_sheep;  // label per observed sheep (-1 noise); empty when none
  std::vector<Vec3> predicted_path_m;  // navigator path of the chosen candidate, if any
  std::int64_t replans = 0;
  std::int64_t infeasible_replans = 0;  // replans with no feasible candidate (braked)
  std::shared_ptr<const PlanExplanation> explanation;  // set once, at navigator.explain_at
};

class Navigator {
 public:
  virtual ~Navigator() = default;
  virtual const char* name() const = 0;
  // The acceleration for this step, within the navigator's caps.
  virtual Vec3 act(const NavigatorObservation& obs) = 0;
  virtual const NavigatorStatus& status() const { return status_; }

 protected:
  NavigatorStatus status_;
};

// Builds the navigator the scenario names (navigator.type).
std::unique_ptr<Navigator> make_navigator(const Scenario& s);

}  // namespace skyherd

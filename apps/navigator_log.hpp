#pragma once
// What the run records of the navigator beyond positions, for the renderer
// and for users: at every replan (a new navigator status),
// - clusters.csv: step,t,agent,cluster — the label the navigator gave each
//   sheep it observed (-1: noise);
// - predicted_paths.csv: step,t,k,x,y,z — the chosen candidate's predicted
//   navigator positions, k = 0..H.
// Both have a header and stay empty for navigators without clusters or plans.
#include <cstdint>
#include <string>

#include "controllers/navigator.hpp"

namespace skyherd {

class NavigatorLog {
 public:
  // Records the status if it is a new replan (status.replans changed).
  void observe(std::int64_t step, double t_s, const NavigatorStatus& status);
  void write(const std::string& clusters_path, const std::string& paths_path) const;

 private:
  std::int64_t last_replans_ = -1;
  std::string clusters_ = "step,t,agent,cluster\n";
  std::string paths_ = "step,t,k,x,y,z\n";
};

// explain.json: one replan in full (every candidate's schedule, end state and
// each critic's raw and weighted score).
void write_explanation_json(const std::string& path, const PlanExplanation& e);

}  // namespace skyherd

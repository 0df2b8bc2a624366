#pragma once
// The navigator's internal model (section 4.2, "short-horizon prediction"):
// for one candidate, the observed sheep are stepped with a sheep behaviour
// (agents/sheep_behaviour.hpp: by default the world's own type, its
// prediction use) and explicit Euler
// (core/integrator.hpp), the navigator following the candidate's schedule.
// No Bullet: feasibility is a plain distance check on the predicted states.
#include <memory>
#include <string>
#include <vector>

#include "agents/sheep_behaviour.hpp"
#include "agents/sheep_model.hpp"
#include "controllers/dwa/candidates.hpp"
#include "core/limits.hpp"
#include "core/vec.hpp"

namespace skyherd {

// The state a replan starts from: the navigator and the sheep it observes,
// ordered so that the n_active sheep to predict come first (the rest coast at
// constant velocity, still seen by the predicted ones).
struct PredictionStart {
  Vec3 nav_p_m = Vec3::Zero();
  Vec3 nav_v_mps = Vec3::Zero();
  std::vector<Vec3> sheep_p_m;
  std::vector<Vec3> sheep_v_mps;
  int n_active = 0;
};

struct RolloutConfig {
  double dt_pred_s = 0;
  int horizon_steps = 0;
  MotionLimits nav_limits;
  double r_indiv_m = 0;
  double altitude_floor_m = 0;  // hard floor: below it the candidate is infeasible
};

// A predicted rollout, steps 0..H (0 is the start).
struct Rollout {
  int n_sheep = 0;
  int n_steps = 0;                     // H
  std::vector<Vec3> nav_p_m;           // H+1
  std::vector<Vec3> nav_a_mps2;        // H: the schedule as executed
  Vec3 nav_v_end_mps = Vec3::Zero();
  std::vector<Vec3> sheep_p_m;         // (H+1) * n, step-major
  std::vector<Vec3> sheep_v_end_mps;   // n, at step H
  std::vector<double> nav_sheep_min_m; // H+1: navigator to its nearest sheep
  std::vector<double> min_altitude_m;  // H+1: lowest of the navigator and the sheep
  double min_sheep_pair_m = 0;         // over steps 0..H, pairs that see each other
  bool feasible = true;
  std::string infeasible_reason;       // "collision" or "altitude"

  const Vec3& sheep(int step, int i) const { return sheep_p_m[step * n_sheep + i]; }
};

class InternalModel {
 public:
  InternalModel(const SheepBehaviour& sheep_model, const RolloutConfig& cfg);
  InternalModel(const InternalModel& o);
  InternalModel(InternalModel&&) = default;
  // Predicts one candidate into *out (buffers reused between calls).
  void roll_out(const PredictionStart& start, const Candidate& c, Rollout* out);

 private:
  std::unique_ptr<SheepBehaviour> sheep_;  // its own copy: scratch buffers and state per thread
  RolloutConfig cfg_;
  std::vector<Vec3> p_, v_, a_;
};

}  // namespace skyherd

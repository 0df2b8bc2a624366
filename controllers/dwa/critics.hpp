#pragma once
// The six critics of J (eq. (cost)), in the paper's order. Terminal ones score
// the end of the horizon, path ones every predicted step.
#include <memory>

#include "controllers/dwa/critic.hpp"
#include "core/dwa_params.hpp"

namespace skyherd {

// c_vel = -gamma v_scale eta (eq. (cost_vel)): the target's mean velocity at
// T towards its goal, ignored beyond phi_max, fading near the goal.
class VelocityCritic : public Critic {
 public:
  explicit VelocityCritic(const VelocityCriticParams& p) : Critic("velocity", p.weight), p_(p) {}
  double score(const PlanContext& ctx, const Rollout& r) const override;

 private:
  VelocityCriticParams p_;
};

// c_pos = -((1 - g_far) R_align + g_far R_prog) (eq. (drivePot_def)).
class PositionCritic : public Critic {
 public:
  explicit PositionCritic(const PositionCriticParams& p) : Critic("position", p.weight), p_(p) {}
  double score(const PlanContext& ctx, const Rollout& r) const override;
  // The two regimes and their blend, for tests and explain dumps.
  double g_far(double d0_m) const;
  double r_align(const PlanContext& ctx, const Rollout& r) const;
  double r_prog(const PlanContext& ctx, const Rollout& r) const;

 private:
  PositionCriticParams p_;
};

// c_obs = delta (1 + delta), delta = max(0, d_min(T) - (R_d - beta_obs)).
class ObservationCritic : public Critic {
 public:
  explicit ObservationCritic(const ObservationCriticParams& p)
      : Critic("observation", p.weight), p_(p) {}
  double score(const PlanContext& ctx, const Rollout& r) const override;

 private:
  ObservationCriticParams p_;
};

// c_split(t) = (1/|C|) sum_i w_i b_i xi_i (eq. (avoid_step_cost)), averaged
// over the predicted steps.
class SplitCritic : public Critic {
 public:
  explicit SplitCritic(const SplitCriticParams& p) : Critic("split", p.weight), p_(p) {}
  double score(const PlanContext& ctx, const Rollout& r) const override;
  double step_cost(const PlanContext& ctx, const Rollout& r, int step) const;

 private:
  SplitCriticParams p_;
};

// max over the horizon of delta (1 + delta), delta = max(0, 2 r_safe - d_min(t))
// (eq. (safe_step_cost)).
class ClearanceCritic : public Critic {
 public:
  explicit ClearanceCritic(const ClearanceCriticParams& p) : Critic("clearance", p.weight) {}
  double score(const PlanContext& ctx, const Rollout& r) const override;
};

// max over the horizon of delta (1 + delta), delta = max(0, z_min - lowest
// altitude of the navigator and the predicted sheep) (eq. (alt_step_cost)).
class AltitudeCritic : public Critic {
 public:
  explicit AltitudeCritic(const AltitudeCriticParams& p) : Critic("altitude", p.weight), p_(p) {}
  double score(const PlanContext& ctx, const Rollout& r) const override;

 private:
  AltitudeCriticParams p_;
};

// The six, in the paper's order.
std::vector<std::unique_ptr<Critic>> make_critics(const DwaCriticParams& p);

}  // namespace skyherd

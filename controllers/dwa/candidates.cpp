#include "controllers/dwa/candidates.hpp"

#include <algorithm>
#include <cmath>

#include "agents/caps.hpp"

namespace skyherd {

const char* candidate_kind_name(Candidate::Kind k) {
  switch (k) {
    case Candidate::Kind::Accelerate: return "accelerate";
    case Candidate::Kind::Zero: return "zero";
    case Candidate::Kind::Brake: return "brake";
  }
  return "?";
}

namespace {

// Durations as whole prediction steps, in [1, horizon steps], without repeats.
std::vector<int> duration_steps(const std::vector<double>& durations_s, double dt_pred_s,
                                int horizon_steps) {
  std::vector<int> steps;
  for (double d : durations_s) {
    const int k = std::clamp(static_cast<int>(std::lround(d / dt_pred_s)), 1, horizon_steps);
    if (std::find(steps.begin(), steps.end(), k) == steps.end()) steps.push_back(k);
  }
  return steps;
}

double vertical_acceleration(double level, const MotionLimits& lim) {
  return level >= 0 ? level * lim.a_max_up_mps2 : level * lim.a_max_down_mps2;
}

}  // namespace

std::vector<Candidate> generate_candidates(const DwaCandidateParams& prm, const MotionLimits& lim,
                                           double dt_pred_s, double horizon_s) {
  const int horizon_steps = std::max(1, static_cast<int>(std::lround(horizon_s / dt_pred_s)));
  std::vector<Candidate> out;
  out.push_back({Candidate::Kind::Zero, Vec3::Zero(), 0});
  out.push_back({Candidate::Kind::Brake, Vec3::Zero(), 0});
  const std::vector<int> steps = duration_steps(prm.accel_durations_s, dt_pred_s, horizon_steps);
  for (int h = 0; h < prm.n_headings; ++h) {
    const double heading = 2.0 * kPi * h / prm.n_headings;
    for (double hor : prm.hor_levels)
      for (double ver : prm.vert_levels) {
        const Vec3 a(hor * lim.a_max_hor_mps2 * std::cos(heading),
                     hor * lim.a_max_hor_mps2 * std::sin(heading), vertical_acceleration(ver, lim));
        for (int k : steps) out.push_back({Candidate::Kind::Accelerate, a, k * dt_pred_s});
      }
  }
  return out;
}

Vec3 candidate_acceleration(const Candidate& c, double t_s, const Vec3& v, const MotionLimits& lim,
                            double dt_s, double tau_s) {
  switch (c.kind) {
    case Candidate::Kind::Zero:
      return Vec3::Zero();
    case Candidate::Kind::Brake:
      return track_velocity(lim, Vec3::Zero(), v, tau_s);
    case Candidate::Kind::Accelerate:
      break;
  }
  // Half a step of slack so a duration of k steps gives exactly k steps.
  if (t_s >= c.accel_duration_s - 0.5 * dt_s) return Vec3::Zero();
  // Projecting v + a dt onto the velocity caps moves it by at most |a dt|
  // (projection onto a convex set is non-expansive), so the result stays
  // within the acceleration caps too.
  return (saturate_velocity(lim, v + c.a_mps2 * dt_s) - v) / dt_s;
}

}  // namespace skyherd

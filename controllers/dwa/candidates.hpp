#pragma once
// Motion candidates of the paper's navigator (section 4.2, "candidate
// generation"): the horizontal acceleration discretised in heading and
// magnitude, the vertical one in magnitude, both over the navigator's caps;
// for each acceleration, the length N_acc of the accelerating segment. A
// candidate accelerates for N_acc prediction steps, then holds its velocity
// to the horizon. Zero acceleration and a braking candidate are always in.
#include <vector>

#include "core/dwa_params.hpp"
#include "core/limits.hpp"
#include "core/vec.hpp"

namespace skyherd {

struct Candidate {
  enum class Kind { Accelerate, Zero, Brake };
  Kind kind = Kind::Zero;
  Vec3 a_mps2 = Vec3::Zero();  // Accelerate: the sampled acceleration, within the caps
  double accel_duration_s = 0;  // Accelerate: N_acc * dt_pred
};

const char* candidate_kind_name(Candidate::Kind k);

// All candidates in a fixed order: zero, brake, then headings x horizontal
// levels x vertical levels x durations. Durations are rounded to whole
// prediction steps (at least one, at most the horizon) and repeats dropped.
std::vector<Candidate> generate_candidates(const DwaCandidateParams& prm, const MotionLimits& lim,
                                           double dt_pred_s, double horizon_s);

// The acceleration a candidate commands at time t_s after its start, at
// velocity v: within the acceleration caps, and such that v + a dt stays
// within the velocity caps (the sampled acceleration is cut where it would
// push v past them; braking tracks zero velocity with the tracking law and
// time constant tau_s >= dt_s, navigator.tau).
Vec3 candidate_acceleration(const Candidate& c, double t_s, const Vec3& v_mps,
                            const MotionLimits& lim, double dt_s, double tau_s);

}  // namespace skyherd

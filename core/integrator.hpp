#pragma once
// The paper's difference equations (eqs. (sheep), (dog)): explicit Euler,
//   p(k+1) = p(k) + v(k) dt,   v(k+1) = v(k) + a(k) dt.
// The one implementation used by the engine and by the navigator's internal
// model alike.
#include "core/vec.hpp"

namespace skyherd {

inline void euler_step(Vec3* p_m, Vec3* v_mps, const Vec3& a_mps2, double dt_s) {
  *p_m += *v_mps * dt_s;
  *v_mps += a_mps2 * dt_s;
}

}  // namespace skyherd

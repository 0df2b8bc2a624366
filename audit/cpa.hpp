#pragma once
// Closest point of approach and profile violations of a pair between two
// samples, in closed form (docs/audit.md, "Between samples"). Both agents move
// in straight lines at constant speed, so the separation is
// r(s) = r0 + s (r1 - r0), s in [0, 1], and the relative velocity is
// w = (r1 - r0) / h. Every squared distance along the segment is a quadratic
// in s, every vertical separation and altitude is linear, so each profile's
// violating set on the segment is one interval, found from the roots.
#include "audit/separation_profile.hpp"
#include "core/vec.hpp"

namespace skyherd {

// One pair over one interval of length h_s > 0.
struct PairSegment {
  Vec3 r0 = Vec3::Zero(), r1 = Vec3::Zero();  // p_a - p_b at the two samples
  double za0 = 0, za1 = 0, zb0 = 0, zb1 = 0;  // the two centres' altitudes at the samples
  double h_s = 1;

  Vec3 at(double s) const { return s == 1 ? r1 : s == 0 ? r0 : Vec3(r0 + s * (r1 - r0)); }
  Vec3 w_mps() const { return (r1 - r0) / h_s; }
};

// The minimum of |r(s)| over s in [lo, hi] (0 <= lo <= hi <= 1) and where it is.
struct Approach {
  double s = 0;
  double distance_m = 0;
};
Approach closest_approach(const PairSegment& seg, double lo = 0, double hi = 1);

// How deep the separation r lies in p's volume, 1 on its boundary, < 1
// inside: sphere |r| / D; cylinder max(h / D, v / H); ellipsoid
// sqrt((h / a)^2 + (v / c)^2); well_clear: its cylinder DTHR x ZTHR (the
// tau_mod part has no depth of its own).
double separation_ratio(const SeparationProfile& p, const Vec3& r);

// Whether separation r with relative velocity w and altitudes za, zb
// violates p at one instant (the definitions in separation_profile.hpp).
bool violates(const SeparationProfile& p, const Vec3& r, const Vec3& w_mps, double za, double zb);

// Modified tau [s] of DAIDALUS's WCV_TAUMOD, horizontal: (D^2 - h^2) /
// (r_xy . w_xy) while closing (r_xy . w_xy < 0), else -1.
double tau_mod_s(double dmod_m, const Vec3& r, const Vec3& w_mps);

// p on one segment: the closure [s_lo, s_hi] of the set of s where r(s)
// violates p (an interval), whether r1 itself does (decided by violates(),
// so it agrees bit for bit with the test at that sample), and over
// [s_lo, s_hi] where separation_ratio and |r| are smallest.
struct SegmentViolation {
  bool any = false;  // some s in [0, 1] violates
  double s_lo = 0, s_hi = 0;
  bool at_end = false;  // r1 violates
  double s_cpa = 0, ratio_cpa = 0;
  Approach closest;
};
SegmentViolation violation_on_segment(const SeparationProfile& p, const PairSegment& seg);

}  // namespace skyherd

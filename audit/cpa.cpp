#include "audit/cpa.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skyherd {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// An interval of s on the real line; empty when lo > hi.
struct Interval {
  double lo = -kInf, hi = kInf;
  bool empty() const { return !(lo <= hi); }
};

Interval intersect(Interval a, const Interval& b) {
  a.lo = std::max(a.lo, b.lo);
  a.hi = std::min(a.hi, b.hi);
  return a;
}

const Interval kAll{};
const Interval kNone{kInf, -kInf};

// {s : a s^2 + 2 b s + c < 0} for a >= 0, where a = 0 implies b = 0 (every
// caller's a is a squared norm and b a dot product with the same vector).
// The roots use the cancellation-free form q = -(b + sign(b) sqrt(disc)).
Interval below_quadratic(double a, double b, double c) {
  if (a == 0) return c < 0 ? kAll : kNone;
  const double disc = b * b - a * c;
  if (!(disc > 0)) return kNone;  // the minimum, -disc / a, is not below 0
  const double q = -(b + std::copysign(std::sqrt(disc), b));
  double s1 = q / a, s2 = c / q;  // q != 0: disc > 0
  if (s1 > s2) std::swap(s1, s2);
  return {s1, s2};
}

// {s : |z0 + s dz| < h}.
Interval below_linear_abs(double z0, double dz, double h) {
  if (dz == 0) return std::abs(z0) < h ? kAll : kNone;
  double s1 = (-h - z0) / dz, s2 = (h - z0) / dz;
  if (s1 > s2) std::swap(s1, s2);
  return {s1, s2};
}

// {s : z0 + s (z1 - z0) >= zmin}.
Interval at_or_above(double z0, double z1, double zmin) {
  if (zmin == -kInf) return kAll;
  const double dz = z1 - z0;
  if (dz == 0) return z0 >= zmin ? kAll : kNone;
  const double s = (zmin - z0) / dz;
  return dz > 0 ? Interval{s, kInf} : Interval{-kInf, s};
}

// r scaled so that the ellipsoid becomes the unit sphere.
Vec3 ellipsoid_scaled(const SeparationProfile& p, const Vec3& r) {
  return Vec3(r.x() / p.distance_m, r.y() / p.distance_m, r.z() / p.vertical_m);
}

// The violating set of s on the whole line (before [0, 1]).
Interval violating_set(const SeparationProfile& p, const PairSegment& seg) {
  const Vec3 d = seg.r1 - seg.r0;
  Interval s = intersect(at_or_above(seg.za0, seg.za1, p.min_altitude_m), at_or_above(seg.zb0, seg.zb1, p.min_altitude_m));
  const double D2 = p.distance_m * p.distance_m;
  switch (p.kind) {
    case VolumeKind::Sphere:
      return intersect(s, below_quadratic(d.squaredNorm(), seg.r0.dot(d), seg.r0.squaredNorm() - D2));
    case VolumeKind::Ellipsoid: {
      const Vec3 q0 = ellipsoid_scaled(p, seg.r0), qd = ellipsoid_scaled(p, d);
      return intersect(s, below_quadratic(qd.squaredNorm(), q0.dot(qd), q0.squaredNorm() - 1));
    }
    case VolumeKind::Cylinder: {
      const Eigen::Vector2d x0 = horizontal(seg.r0), dh = horizontal(d);
      s = intersect(s, below_linear_abs(seg.r0.z(), d.z(), p.vertical_m));
      return intersect(s, below_quadratic(dh.squaredNorm(), x0.dot(dh), x0.squaredNorm() - D2));
    }
    case VolumeKind::WellClear: {
      s = intersect(s, below_linear_abs(seg.r0.z(), d.z(), p.vertical_m));
      const Eigen::Vector2d x0 = horizontal(seg.r0), dh = horizontal(d);
      const double a = dh.squaredNorm(), b = x0.dot(dh), c = x0.squaredNorm() - D2;
      // Inside D: (t_in, t_out). Outside, closing with miss distance h_cpa <
      // D: tau_mod < T' (T' = tau / h in units of s) from the smaller root
      // q1 of Q(s) = |x|^2 + T' (x . dh) - D^2 on (DAIDALUS's
      // horizontal_WCV_interval): Q(t_in) = T' (x . dh) < 0 there, so
      // q1 <= t_in and the set is (q1, t_out). h_cpa < D is the same as
      // (t_in, t_out) being non-empty.
      const Interval inside = below_quadratic(a, b, c);
      if (inside.empty() || a == 0) return intersect(s, inside);
      const double t_scaled = p.tau_s / seg.h_s;
      const Interval tau = below_quadratic(a, b + 0.5 * t_scaled * a, c + t_scaled * b);
      const double q1 = tau.empty() ? inside.lo : std::min(tau.lo, inside.lo);
      return intersect(s, Interval{q1, inside.hi});
    }
  }
  return kNone;
}

// The minimum of separation_ratio over [lo, hi]. The ratio is convex in s
// (a norm of an affine function, or the largest of two), so it is reached
// at an end, at the stationary point of a piece, or where two pieces cross.
void minimise_ratio(const SeparationProfile& p, const PairSegment& seg, double lo, double hi, double* s_best,
                    double* ratio_best) {
  const Vec3 d = seg.r1 - seg.r0;
  double cand[8];
  int n = 0;
  cand[n++] = lo;
  cand[n++] = hi;
  auto add_min_of = [&](double x0_dot_dx, double dx2) {
    if (dx2 > 0) cand[n++] = -x0_dot_dx / dx2;
  };
  switch (p.kind) {
    case VolumeKind::Sphere: add_min_of(seg.r0.dot(d), d.squaredNorm()); break;
    case VolumeKind::Ellipsoid: {
      const Vec3 q0 = ellipsoid_scaled(p, seg.r0), qd = ellipsoid_scaled(p, d);
      add_min_of(q0.dot(qd), qd.squaredNorm());
      break;
    }
    case VolumeKind::Cylinder:
    case VolumeKind::WellClear: {
      const Eigen::Vector2d x0 = horizontal(seg.r0), dh = horizontal(d);
      add_min_of(x0.dot(dh), dh.squaredNorm());
      if (d.z() != 0) cand[n++] = -seg.r0.z() / d.z();
      // h^2 / D^2 = z^2 / H^2: A s^2 + 2 B s + C = 0.
      const double iD2 = 1 / (p.distance_m * p.distance_m), iH2 = 1 / (p.vertical_m * p.vertical_m);
      const double A = dh.squaredNorm() * iD2 - d.z() * d.z() * iH2;
      const double B = x0.dot(dh) * iD2 - seg.r0.z() * d.z() * iH2;
      const double C = x0.squaredNorm() * iD2 - seg.r0.z() * seg.r0.z() * iH2;
      if (A == 0) {
        if (B != 0) cand[n++] = -C / (2 * B);
      } else {
        const double disc = B * B - A * C;
        if (disc >= 0) {
          cand[n++] = (-B - std::sqrt(disc)) / A;
          cand[n++] = (-B + std::sqrt(disc)) / A;
        }
      }
      break;
    }
  }
  *s_best = lo;
  *ratio_best = kInf;
  for (int k = 0; k < n; ++k) {
    const double s = std::clamp(cand[k], lo, hi);
    const double r = separation_ratio(p, seg.at(s));
    if (r < *ratio_best || (r == *ratio_best && s < *s_best)) {
      *ratio_best = r;
      *s_best = s;
    }
  }
}

}  // namespace

Approach closest_approach(const PairSegment& seg, double lo, double hi) {
  const Vec3 d = seg.r1 - seg.r0;
  const double a = d.squaredNorm();
  double s = lo;
  if (a > 0) s = std::clamp(-seg.r0.dot(d) / a, lo, hi);
  // The ends themselves, so that a minimum at a sample has that sample's bits.
  Approach best{s, seg.at(s).norm()};
  for (double e : {lo, hi}) {
    const double x = seg.at(e).norm();
    if (x < best.distance_m) best = {e, x};
  }
  return best;
}

double separation_ratio(const SeparationProfile& p, const Vec3& r) {
  switch (p.kind) {
    case VolumeKind::Sphere: return r.norm() / p.distance_m;
    case VolumeKind::Ellipsoid: return ellipsoid_scaled(p, r).norm();
    case VolumeKind::Cylinder:
    case VolumeKind::WellClear:
      return std::max(std::hypot(r.x(), r.y()) / p.distance_m, std::abs(r.z()) / p.vertical_m);
  }
  return kInf;
}

double tau_mod_s(double dmod_m, const Vec3& r, const Vec3& w) {
  const Eigen::Vector2d x = horizontal(r), v = horizontal(w);
  const double sv = x.dot(v);
  return sv < 0 ? (dmod_m * dmod_m - x.squaredNorm()) / sv : -1;
}

bool violates(const SeparationProfile& p, const Vec3& r, const Vec3& w, double za, double zb) {
  if (!(za >= p.min_altitude_m && zb >= p.min_altitude_m)) return false;
  const double D2 = p.distance_m * p.distance_m;
  switch (p.kind) {
    case VolumeKind::Sphere: return r.squaredNorm() < D2;
    case VolumeKind::Ellipsoid: return ellipsoid_scaled(p, r).squaredNorm() < 1;
    case VolumeKind::Cylinder:
      return std::abs(r.z()) < p.vertical_m && r.x() * r.x() + r.y() * r.y() < D2;
    case VolumeKind::WellClear: {
      if (!(std::abs(r.z()) < p.vertical_m)) return false;
      const Eigen::Vector2d x = horizontal(r), v = horizontal(w);
      const double h2 = x.squaredNorm();
      if (h2 < D2) return true;
      const double sv = x.dot(v), v2 = v.squaredNorm();
      if (!(sv < 0)) return false;  // not closing (also v = 0)
      const double hcpa2 = h2 - sv * sv / v2;
      // tau_mod = (D^2 - h^2) / sv < tau, multiplied by sv < 0.
      return hcpa2 < D2 && D2 - h2 > p.tau_s * sv;
    }
  }
  return false;
}

SegmentViolation violation_on_segment(const SeparationProfile& p, const PairSegment& seg) {
  SegmentViolation out;
  const Interval s = intersect(violating_set(p, seg), Interval{0, 1});
  out.at_end = violates(p, seg.r1, seg.w_mps(), seg.za1, seg.zb1);
  if (!s.empty() && s.lo < s.hi) {
    out.any = true;
    out.s_lo = s.lo;
    out.s_hi = out.at_end ? 1 : s.hi;
  } else if (out.at_end) {
    out.any = true;
    out.s_lo = out.s_hi = 1;
  } else {
    return out;
  }
  minimise_ratio(p, seg, out.s_lo, out.s_hi, &out.s_cpa, &out.ratio_cpa);
  out.closest = closest_approach(seg, out.s_lo, out.s_hi);
  return out;
}

}  // namespace skyherd

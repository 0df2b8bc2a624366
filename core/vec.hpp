#pragma once
// Vector type used throughout skyherd. Eigen's fixed 3-vector of doubles
// (24 bytes, no alignment requirement, safe in std::vector).
#include <Eigen/Core>

namespace skyherd {

using Vec3 = Eigen::Vector3d;

// Horizontal part of a vector (z dropped), as used by the horizontal caps.
inline Eigen::Vector2d horizontal(const Vec3& v) { return {v.x(), v.y()}; }

}  // namespace skyherd

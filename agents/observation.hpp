#pragma once
// What the navigator observes (eq. (obs) with R_d): the sheep within its
// sensing radius, in increasing index order.
#include <vector>

#include "core/vec.hpp"

namespace skyherd {

std::vector<int> sheep_within(const Vec3* sheep_p_m, int n, const Vec3& center_m, double radius_m);

}  // namespace skyherd

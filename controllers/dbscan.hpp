#pragma once
// DBSCAN (Ester, Kriegel, Sander, Xu 1996) over the sheep the navigator
// observes, for the selection of the guidance target (paper section 4.1,
// docs/clustering.md).
//
// Definitions, as in the original:
// - the neighbourhood of p is every point q (p itself included) with
//   |p - q| <= eps (tested as |p - q|^2 <= eps^2);
// - p is a core point when its neighbourhood holds at least min_pts points
//   (p counted), so with min_pts = 1 every point is core and DBSCAN is
//   single-linkage clustering at radius eps: a lone straggler is a cluster;
// - a cluster is a maximal set of cores connected through neighbourhoods, plus
//   the non-core points (border points) in the neighbourhood of one of them;
// - a point that is neither core nor border is noise, label -1.
//
// Labels are canonical, so the same points in the same order always give the
// same labels and tests can state them by hand:
// - clusters are numbered 0..K-1 in order of their lowest member index;
// - a border point within reach of several clusters belongs to the one with
//   the lowest label (as in the original's sequential expansion, where the
//   first cluster to reach a border point keeps it);
// - when that lowest-labelled cluster would be the one started from the border
//   point itself (the border point is the lowest-index member of every cluster
//   that can reach it), it joins the cluster of its lowest-index core
//   neighbour.
#include <vector>

#include "core/vec.hpp"

namespace skyherd {

constexpr int kDbscanNoise = -1;

// Labels per point: 0..K-1, or kDbscanNoise. Throws std::invalid_argument for
// eps_m < 0 (or not finite) and min_pts < 1. O(N) neighbour queries on a
// uniform grid of cell eps; O(N^2) at worst (every point within eps of all).
std::vector<int> dbscan(const std::vector<Vec3>& points_m, double eps_m, int min_pts);

// Number of clusters in a labelling (its largest label + 1).
int dbscan_cluster_count(const std::vector<int>& labels);

}  // namespace skyherd

#pragma once
// The scenario: everything constant about a run (the mjModel of skyherd).
// Loaded and validated by scenarios/; never modified once a run starts.
// Units are in the field names; docs/parameters.md gives every default and
// its reason.
#include <cstdint>
#include <string>
#include <vector>

#include "core/dwa_params.hpp"
#include "core/limits.hpp"
#include "core/vec.hpp"

namespace skyherd {

// The paper's reference-velocity sheep model (section 3) plus the tracking law
// that turns v_ref into an acceleration (not given by the paper).
struct SheepModelParams {
  double w_coh = 0;       // cohesion weight [1/s]
  double w_sep = 0;       // separation weight [m^3/s]
  double w_ali = 0;       // alignment weight [-]
  double w_esc = 0;       // evasion weight [m^3/s]
  double w_v = 0;         // virtual resting neighbours in the alignment mean [-]
  double delta_m = 0;     // smoothing of the inflated distance [m]
  double tau_s = 0;       // velocity-tracking time constant, >= dt [s]
};

// One seeded cluster of the initial placement.
struct ClusterSpec {
  Vec3 center_m = Vec3::Zero();
  double spread_m = 0;  // sheep are placed uniformly in a ball of this radius
};

// Random cluster layouts: centres and spreads drawn from the seed.
struct RandomClustersSpec {
  int n_clusters = 0;
  Vec3 region_min_m = Vec3::Zero();  // box the centres are drawn from
  Vec3 region_max_m = Vec3::Zero();
  double spread_min_m = 0;
  double spread_max_m = 0;
  double min_center_gap_m = 0;  // centres at least this far apart
};

enum class PlacementType { Explicit, Clusters, RandomClusters };

struct PlacementSpec {
  PlacementType type = PlacementType::Clusters;
  std::vector<Vec3> positions_m;    // Explicit
  std::vector<ClusterSpec> clusters;  // Clusters
  RandomClustersSpec random;        // RandomClusters
  double min_spacing_m = 0;         // seeded placements keep centres this far apart
};

struct SheepSpec {
  int count = 0;                   // N, the total (divided among clusters)
  double sensing_radius_m = 0;     // R_s
  MotionLimits limits;
  SheepModelParams model;
  PlacementSpec placement;
};

// Strömbom et al. 2014 collect/drive heuristic in 3D (baselines.md).
struct StrombomParams {
  double r_a_m = 0;              // agent interaction distance
  double drive_factor = 0;       // drive point r_a * drive_factor * sqrt(N) behind
  double collect_exponent = 0;   // collect when farthest > r_a * N^collect_exponent
  double collect_offset_factor = 0;  // collect point r_a * this behind the straggler
  double hold_factor = 0;        // hold when within hold_factor * r_a of a sheep
  double tracking_gain_per_s = 0;  // v_ref = gain * (target - p), capped
};

enum class NavigatorType { Idle, Strombom, Dwa };

struct NavigatorSpec {
  NavigatorType type = NavigatorType::Strombom;
  Vec3 start_m = Vec3::Zero();
  double sensing_radius_m = 0;  // R_d
  MotionLimits limits;
  double tau_s = 0;             // tracking time constant of its velocity law
  StrombomParams strombom;
  DwaParams dwa;
};

enum class ContactResponse { None, Bounce };

struct Scenario {
  std::string source_path;   // file it was loaded from, for messages
  std::uint64_t seed = 0;
  double dt_s = 0;
  double duration_s = 0;
  Vec3 goal_m = Vec3::Zero();
  double goal_radius_m = 0;  // epsilon
  bool stop_when_all_in_goal = true;
  double r_indiv_m = 0;      // body radius of every drone
  double r_safe_m = 0;       // inflated safety radius, > r_indiv
  double altitude_floor_m = 0;  // hard floor: below it is a violation
  ContactResponse contact_response = ContactResponse::None;
  SheepSpec sheep;
  NavigatorSpec navigator;
  int record_every = 1;      // write every k-th step to trajectory.csv

  // Number of integration steps in the full duration.
  std::int64_t max_steps() const;
};

}  // namespace skyherd

#pragma once
// The events of one separation profile over a trajectory, pair by pair, with
// m-of-n persistence (docs/audit.md, "Profiles"). Private to audit/: the
// Auditor feeds it, per interval [t_k, t_k+1], what the closed-form geometry
// (audit/cpa.hpp) found for each pair that came close, and turns its closed
// events into ProfileEvents.
//
// Time is counted in samples. Sample k is "in violation" for a pair when
//   - the pair violates the profile at t_k, or
//   - it violates somewhere strictly between t_k and t_k+1 while violating at
//     neither sample (a crossing that the samples missed).
// A violation that runs into sample k+1 from inside the interval belongs to
// sample k+1; one that leaves sample k belongs to sample k. So a blip at one
// sample counts once, not also for the intervals on either side.
//
// Persistence m of n: an event opens at the first sample at which at least m
// of the last n samples (that sample included) are in violation, and takes in
// those samples; it stays open while that holds and closes at the first
// sample at which it no longer does. Samples in violation that never reach m
// of n are "suppressed". With m = n = 1 events are runs of consecutive
// samples in violation.
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "core/vec.hpp"

namespace skyherd {

// Figures over a stretch of time in violation: its span, where the profile's
// separation ratio is smallest (the closest point of approach in the
// profile's terms) and where the centre distance is smallest.
struct Stretch {
  bool empty = true;
  double t_start_s = 0, t_end_s = 0;
  double ratio_cpa = std::numeric_limits<double>::infinity();
  double t_cpa_s = 0;
  Vec3 r_cpa = Vec3::Zero();  // separation at t_cpa
  double min_distance_m = std::numeric_limits<double>::infinity();
  double t_min_s = 0;

  // Ties keep the earlier time.
  void merge(const Stretch& o);
};

// What one interval [t_k, t_k+1] says about one pair.
struct PairStep {
  std::uint64_t key = 0;  // the pair, in the Auditor's key order
  Stretch segment;        // violation between the samples (may end at t_k+1)
  bool next_violates = false;  // the pair violates at t_k+1
  Stretch next_point;          // its figures at t_k+1, when next_violates
};

struct TrackedEvent {
  std::uint64_t key = 0;
  Stretch figures;
  std::int64_t samples = 0;  // samples in violation in the event
  bool open_at_end = false;
};

class ProfileTracker {
 public:
  ProfileTracker(int m, int n);

  // The pairs in violation at the first sample (next_violates entries only),
  // sorted by key.
  void seed(const std::vector<PairStep>& first);
  // Decides sample k from the steps of [t_k, t_k+1] (sorted by key; pairs
  // not listed have no violation there, nor at t_k+1).
  void advance(std::int64_t k, const std::vector<PairStep>& steps);
  // Decides the last sample and closes what is open.
  void finish(std::int64_t k_last);

  // Events that ended, for the caller to take and clear.
  std::vector<TrackedEvent>& closed() { return closed_; }
  std::int64_t samples_in_events() const { return in_events_; }
  std::int64_t suppressed_samples() const { return suppressed_; }

 private:
  struct Track {
    std::uint64_t key = 0;
    bool next_violates = false;  // sample k+1 (not decided yet) violates at its time
    Stretch next_point;          // figures at that sample
    Stretch carry;               // the violation running into it from the interval before
    std::uint64_t history = 0;   // bit i: sample (last - i) was in violation
    bool open = false;
    TrackedEvent event;
    std::vector<std::pair<std::int64_t, Stretch>> pending;  // in violation, not yet in an event
  };
  void decide(Track* tr, std::int64_t k, const PairStep* step);
  bool idle(const Track& tr) const;

  int m_, n_;
  std::uint64_t window_mask_;
  std::vector<Track> tracks_, next_;  // sorted by key
  std::vector<TrackedEvent> closed_;
  std::int64_t in_events_ = 0, suppressed_ = 0;
};

}  // namespace skyherd

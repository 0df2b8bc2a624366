#include "audit/profile_tracker.hpp"

#include <bitset>
#include <stdexcept>

namespace skyherd {

void Stretch::merge(const Stretch& o) {
  if (o.empty) return;
  if (empty) {
    *this = o;
    return;
  }
  t_start_s = std::min(t_start_s, o.t_start_s);
  t_end_s = std::max(t_end_s, o.t_end_s);
  if (o.ratio_cpa < ratio_cpa || (o.ratio_cpa == ratio_cpa && o.t_cpa_s < t_cpa_s)) {
    ratio_cpa = o.ratio_cpa;
    t_cpa_s = o.t_cpa_s;
    r_cpa = o.r_cpa;
  }
  if (o.min_distance_m < min_distance_m || (o.min_distance_m == min_distance_m && o.t_min_s < t_min_s)) {
    min_distance_m = o.min_distance_m;
    t_min_s = o.t_min_s;
  }
}

ProfileTracker::ProfileTracker(int m, int n) : m_(m), n_(n) {
  if (!(n >= 1 && n <= 64 && m >= 1 && m <= n)) throw std::invalid_argument("ProfileTracker: need 1 <= m <= n <= 64");
  window_mask_ = n == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1;
}

void ProfileTracker::seed(const std::vector<PairStep>& first) {
  if (!tracks_.empty()) throw std::logic_error("ProfileTracker::seed after the first sample");
  for (const PairStep& s : first) {
    if (!s.next_violates) continue;
    Track tr;
    tr.key = s.key;
    tr.next_violates = true;
    tr.next_point = s.next_point;
    tracks_.push_back(std::move(tr));
  }
}

bool ProfileTracker::idle(const Track& tr) const {
  return !tr.open && tr.pending.empty() && !tr.next_violates && tr.carry.empty;
}

// Sample k of one pair: whether it is in violation and with which figures
// (see the header), then the m-of-n window.
void ProfileTracker::decide(Track* tr, std::int64_t k, const PairStep* step) {
  const bool at_sample = tr->next_violates;
  const bool seg = step && !step->segment.empty;
  const bool into_next = step && step->next_violates;
  Stretch here;
  bool violating = false;
  if (at_sample) {
    violating = true;
    here.merge(tr->carry);
    here.merge(tr->next_point);
    if (seg) here.merge(step->segment);
  } else if (seg && !into_next) {
    violating = true;  // between the samples only
    here = step->segment;
  }
  tr->carry = (!at_sample && seg && into_next) ? step->segment : Stretch{};
  tr->next_violates = into_next;
  tr->next_point = into_next ? step->next_point : Stretch{};

  tr->history = (tr->history << 1) | (violating ? 1u : 0u);
  if (violating) tr->pending.emplace_back(k, here);
  const int in_window = static_cast<int>(std::bitset<64>(tr->history & window_mask_).count());
  if (in_window >= m_) {
    if (!tr->open) {
      tr->open = true;
      tr->event = TrackedEvent{};
      tr->event.key = tr->key;
    }
    for (const auto& [j, s] : tr->pending) {
      tr->event.figures.merge(s);
      ++tr->event.samples;
      ++in_events_;
    }
    tr->pending.clear();
    return;
  }
  if (tr->open) {
    tr->open = false;
    closed_.push_back(tr->event);
    tr->history = 0;  // its samples are spent: the next event needs m of its own
  }
  // A sample j can still join an event that opens at k' > k only if
  // j >= k' - n + 1, so j <= k + 1 - n never will.
  std::size_t drop = 0;
  while (drop < tr->pending.size() && tr->pending[drop].first <= k + 1 - n_) ++drop;
  suppressed_ += static_cast<std::int64_t>(drop);
  tr->pending.erase(tr->pending.begin(), tr->pending.begin() + static_cast<std::ptrdiff_t>(drop));
}

void ProfileTracker::advance(std::int64_t k, const std::vector<PairStep>& steps) {
  next_.clear();
  std::size_t i = 0, j = 0;
  while (i < tracks_.size() || j < steps.size()) {
    Track tr;
    const PairStep* step = nullptr;
    if (j == steps.size() || (i < tracks_.size() && tracks_[i].key < steps[j].key)) {
      tr = std::move(tracks_[i++]);
    } else if (i == tracks_.size() || steps[j].key < tracks_[i].key) {
      tr.key = steps[j].key;
      step = &steps[j++];
    } else {
      tr = std::move(tracks_[i++]);
      step = &steps[j++];
    }
    decide(&tr, k, step);
    if (!idle(tr)) next_.push_back(std::move(tr));
  }
  tracks_.swap(next_);
}

void ProfileTracker::finish(std::int64_t k_last) {
  for (Track& tr : tracks_) {
    decide(&tr, k_last, nullptr);
    if (tr.open) {
      tr.event.open_at_end = true;
      closed_.push_back(tr.event);
      tr.open = false;
    }
    suppressed_ += static_cast<std::int64_t>(tr.pending.size());
    tr.pending.clear();
  }
  tracks_.clear();
}

}  // namespace skyherd

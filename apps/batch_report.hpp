#pragma once
// The reports of a batch directory (docs/batch.md): results.csv, summary.csv,
// summary.md and plots/, rebuilt from DIR/sweep.json and DIR/runs/<id>/ alone,
// in run order, so an unsharded batch, a resumed one and a merge of shards
// give the same files.
#include <string>
#include <vector>

namespace skyherd {

// z for a two-sided 95% interval: the 0.975 quantile of the standard normal.
constexpr double kWilsonZ95 = 1.959963984540054;

struct Interval {
  double lo = 0;
  double hi = 0;
};

// Wilson score interval for k successes out of n (n > 0):
//   centre = (k + z^2/2) / (n + z^2),
//   half   = z / (n + z^2) * sqrt(k (n - k) / n + z^2 / 4).
// 8/10 gives [0.4902, 0.9433].
Interval wilson_interval(int k, int n, double z = kWilsonZ95);

// Quantile q in [0, 1] of sorted values by linear interpolation between order
// statistics (R's type 7, numpy's default): h = (n - 1) q,
// x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]). NaN if empty.
double quantile(const std::vector<double>& sorted, double q);

struct ReportResult {
  int runs = 0;      // rows written (runs present)
  int failed = 0;    // of them, failed
  int missing = 0;   // runs of the sweep with no directory yet
  std::string plot_note;  // why plots were skipped ("" when written)
};

// Writes DIR/results.csv, summary.csv, summary.md (each atomically) and, when
// `plots` and gnuplot is on PATH, DIR/plots/. Throws std::runtime_error.
ReportResult write_reports(const std::string& dir, bool plots);

}  // namespace skyherd

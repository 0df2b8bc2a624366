#pragma once
// `skyherd batch SWEEP.yaml --out DIR [-j N] [--shard I/N]` (docs/batch.md):
// runs every run of a sweep (scenarios/sweep_io.hpp), each in its own child
// process, and writes DIR:
//   sweep.json            the expanded sweep (every run's id, axis values and seed)
//   runs/<id>/            each run's directory (summary.json; error.txt if it failed)
//   results.csv           one row per run, in run order
//   summary.csv/.md       per cell of the sweep (controller and axis values)
//   plots/                success rate against N, completion-time box plots (gnuplot)
//
// Resumable: a run is done iff runs/<id>/ exists, and that directory appears
// by an atomic rename only once complete, so a batch killed at any moment
// (SIGKILL included) and started again redoes nothing that finished. The
// reports are rebuilt from the run directories at the end, in run order,
// so they are the same whatever -j, the shards and the interruptions (the
// wall-clock columns, named with "wall", aside).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/sweep_io.hpp"

namespace skyherd {

// This invocation's share of the runs: those with index % count == index.
struct Shard {
  int index = 0;
  int count = 1;
};

// "I/N" with 0 <= I < N. Throws InputError.
Shard parse_shard(const std::string& text);

// The share of a Slurm array task: SLURM_ARRAY_TASK_ID relative to
// SLURM_ARRAY_TASK_MIN (0 if unset) and divided by SLURM_ARRAY_TASK_STEP (1 if
// unset), out of SLURM_ARRAY_TASK_COUNT. `getenv` is replaceable for tests.
// Throws InputError when the variables are missing or inconsistent.
Shard shard_from_slurm(const std::function<const char*(const char*)>& getenv);

enum class ProgressStyle { None, Bar, Lines };

struct BatchOptions {
  std::string sweep_path;
  std::string out_dir;
  int jobs = 1;                      // runs at once; <= 0: one per core
  Shard shard;
  std::optional<bool> trajectories;  // keep each run's trajectory.csv (default: the sweep's)
  bool plots = true;
  ProgressStyle progress = ProgressStyle::None;  // on stderr
};

struct BatchResult {
  int total = 0;         // runs in the sweep
  int share = 0;         // runs of this shard
  int already_done = 0;  // of the share, complete before this invocation
  int ran = 0;           // of the share, run now
  int failed = 0;        // of the share, recorded as failed (now or before)
  std::string plot_note; // why there are no plots, "" when they were written
};

// Loads the sweep (InputError before any run), then runs the share's runs not
// yet done. Failed runs (invalid scenario, non-finite state, wall-clock limit,
// crash) are recorded in runs/<id>/error.txt and the batch goes on. Throws
// InputError for a bad sweep or an --out holding another sweep, and
// std::runtime_error for I/O problems.
BatchResult run_batch(const BatchOptions& opt);

// sweep.json: the sweep and all its runs, byte-identical for the same sweep
// (it decides whether a directory can be resumed or merged).
std::string sweep_manifest(const Sweep& sw, const std::vector<SweepRun>& runs);

// --- helpers shared with merge ----------------------------------------------

// A run directory is complete when it holds summary.json or error.txt.
bool run_complete(const std::string& run_dir);

// Writes text to path through a temporary file and a rename.
void write_file_atomic(const std::string& path, const std::string& text);

// An exclusive lock on DIR/.batch.lock for the object's lifetime (flock: it
// dies with the process). Throws InputError when another batch or merge holds it.
class DirLock {
 public:
  explicit DirLock(const std::string& dir);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

// Removes hidden leftovers (temporary directories of killed runs) from DIR/runs.
void remove_stale_temporaries(const std::string& runs_dir);

}  // namespace skyherd

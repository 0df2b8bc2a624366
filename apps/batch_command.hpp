#pragma once
// `skyherd batch SWEEP.yaml --out DIR [-j N] [--shard I/N | --shard-from-slurm]`
// and `skyherd merge DIR... --out DIR` (docs/batch.md, docs/slurm.md).
#include <functional>

namespace CLI {
class App;
}

namespace skyherd {

// Adds the `batch` and `merge` subcommands to app. When the parsed command
// line selects one, *action is set to the function that runs it and returns
// the exit status: 0 done (failed runs are recorded, not fatal), 2 bad input
// (a sweep file's FILE:LINE:COL message, bad flags, a refused --out: another
// sweep, run_dir.hpp), 5 a file of the batch could not be written (disk
// full), 1 any other error (I/O, a merge with runs missing). It prints its
// own messages and throws nothing. *action stays empty otherwise.
void add_batch_commands(CLI::App& app, std::function<int()>* action);

}  // namespace skyherd

#pragma once
// `skyherd audit TRAJECTORY.csv [--scenario SCENARIO.yaml] [--r-indiv M ...]
// --out DIR` (docs/audit.md): audits a trajectory CSV and writes audit.json
// and audit.md to DIR (a temporary directory renamed into place, RunDir).
#include <functional>

namespace CLI {
class App;
}

namespace skyherd {

// Adds the `audit` subcommand and its flags to app. When the parsed command
// line selects it, *action is set to the function that runs the audit and
// returns the exit status: 0 clean, 1 violations found, 2 bad input (FILE:LINE
// messages, a refused --out) or the audit could not be completed, 5 audit.json
// or audit.md could not be written. It prints its own messages and throws
// nothing. *action stays empty otherwise.
void add_audit_command(CLI::App& app, std::function<int()>* action);

}  // namespace skyherd

#pragma once
// Auditing a trajectory file: the settings of `skyherd audit` (radii, caps,
// floor from a scenario and/or flags), the audit of a CSV, and the report
// as audit.json and audit.md (docs/audit.md).
#include <optional>
#include <string>
#include <vector>

#include "audit/auditor.hpp"
#include "audit/trajectory_reader.hpp"
#include "core/scenario.hpp"

namespace skyherd {

// Radii, floor and caps of a scenario, and the built-in profiles for its
// radii (not counted as violations): what `skyherd run` checks its own run
// against, and `skyherd audit --scenario` a file.
AuditConfig audit_config_for(const Scenario& s);

// Caps in flag order.
enum CapIndex { kVMaxHor, kVMaxUp, kVMaxDown, kAMaxHor, kAMaxUp, kAMaxDown, kCapCount };
// "v-max-hor", ... as in the flags --sheep-v-max-hor, --navigator-a-max-down.
const char* cap_flag_suffix(int cap);

// What the command line gives; every set value overrides the scenario's.
struct AuditSettings {
  std::string scenario;  // empty: none
  std::optional<double> r_indiv_m, r_safe_m, altitude_floor_m;
  std::optional<double> caps[2][kCapCount];  // [0 sheep, 1 navigator][CapIndex]
  std::optional<int> navigator_id;
  double cap_tolerance_rel = 1e-6;
  double cap_tolerance_abs = 1e-9;
  int closest_pairs = 20;
  long long max_events = 10000;
  // Separation profiles (docs/audit.md, "Profiles"): --profile values
  // (parse_profile_spec) and a --profiles file (audit/profile_file.hpp).
  // Neither: the built-in set, reported but not counted as violations.
  std::vector<std::string> profiles;
  std::string profile_file;  // empty: none
};

struct AuditPlan {
  AuditConfig config;
  TrajectoryReadOptions read;
};

// Loads the scenario if any, applies the flags, checks the result. Throws
// InputError ("skyherd audit: ..." or the scenario's or profile file's
// FILE:LINE:COL message).
AuditPlan plan_audit(const AuditSettings& s);

// Streams the CSV through an Auditor. Throws InputError "FILE:LINE: ...".
AuditReport audit_trajectory_file(const std::string& path, const AuditPlan& plan);

// The report as audit.json (nlohmann, 2-space indent) and audit.md.
std::string audit_json(const AuditReport& r);
std::string audit_markdown(const AuditReport& r);

// One line for the terminal: each profile's events ("contact 0,
// well_clear 3 (not counted)") and the drone-show cap counts.
std::string profiles_summary_line(const AuditReport& r);

}  // namespace skyherd

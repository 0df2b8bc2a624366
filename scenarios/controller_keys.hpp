#pragma once
// The keys of a user's controller (navigator.python.*, navigator.plugin.*),
// once every key and override is read (private to scenarios/): file paths
// given relative to the scenario file are made absolute, so the resolved
// scenario.yaml of a run reproduces it from anywhere; and with navigator.type
// python or plugin the keys it needs are checked (given, the file readable,
// the class name an identifier). Throws InputError at the key.
#include <string>

#include "core/scenario.hpp"
#include "scenarios/locations.hpp"

namespace skyherd {

void finish_controller_keys(Scenario* s, const std::string& scenario_file, const Locations& where);

}  // namespace skyherd

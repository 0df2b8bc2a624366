#pragma once
// The keys of a user's controller (navigator.python.*, navigator.plugin.*),
// once every key and override is read (private to scenarios/): with
// navigator.type python or plugin, the keys it needs are given, the file is
// readable and the class name is an identifier. (Relative paths were made
// absolute when read: schema::Entry::file_path.) Throws InputError at the key.
#include "core/scenario.hpp"
#include "scenarios/locations.hpp"

namespace skyherd {

void check_controller_keys(const Scenario& s, const Locations& where);

}  // namespace skyherd

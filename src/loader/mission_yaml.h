// A mission written back as a YAML mission file (mission-resolved.yaml): block style, keys in the
// field table's order, numbers in SI as the shortest text that reads back to the same double,
// strings plain only where no YAML reader could take them for anything else. Loading the text
// gives the settings it was written from, bit for bit.
#pragma once

#include <string>
#include <string_view>

#include "loader/checked.h"
#include "settings/mission_settings.h"

namespace ascent {

// mission-resolved.yaml for `mission` (usually solve/resolved_settings.h's): one comment line
// saying what the file is, then the mission. Deterministic: no time, no host, no version.
std::string resolved_mission_yaml(const MissionSettings& mission);

namespace loader {

// A mission tree (resolved_tree.h) as YAML, walked with the field table from mission_block().
// An empty list, or an empty mapping of ids, is left out unless the table requires the key: it
// says what its absence says (no targets), and a block list has no block-style form for "none".
std::string mission_yaml(const Checked& mission);

// `text` as a YAML scalar the loader reads back as that very string: plain when it is a word
// (a letter, then letters, digits, _ . - /) that neither YAML 1.2 nor 1.1 resolves to a boolean,
// a null or a number, else double-quoted with the escapes yaml-cpp decodes.
std::string yaml_string(std::string_view text);

// Shortest round trip (fmt's "{}"); .inf, -.inf and .nan for the values without digits.
std::string yaml_number(double value);

}  // namespace loader
}  // namespace ascent

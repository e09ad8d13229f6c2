// The shape check: a YAML document against the field table, with the --set overrides applied on
// the way. It descends only along the table (a fixed depth), never into what the table does not
// know, so a self-referencing anchor or an alias bomb costs nothing: unknown keys are rejected
// without being looked into, and collections are never expanded or printed.
#pragma once

#include <yaml-cpp/node/node.h>

#include "loader/checked.h"
#include "loader/field_table.h"
#include "loader/overrides.h"
#include "loader/source.h"

namespace ascent::loader {

// Throws InputError (syntax or shape) at the first problem, in the order of the table.
Checked walk_mission(const YAML::Node& root, const Source& file, Overrides& overrides);

// `root` checked against `spec` alone, without overrides: a part of a mission given on its own
// (the environment that `ascent atmosphere` reads its MODEL into).
Checked walk_block(const YAML::Node& root, const Source& file, const BlockSpec& spec);

}  // namespace ascent::loader

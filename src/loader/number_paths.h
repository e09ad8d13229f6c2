// Every number of a mission by its path, found through the field table: the one resolver behind
// `--vary`, a target's `vary:` and `optimize.vary`, naming values exactly as the walker names
// them for `--set` and in messages (burn1.tilt.amplitude, vehicle.first.isp, launch_site.latitude).
// A path is resolved once to a route through the settings, so a sweep case or a trial writes its
// value directly, with no text and no YAML per case.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "loader/field_table.h"

namespace ascent::loader {

struct NumberPath {
  struct Step {
    const FieldSpec* block;  // a block or block_list field of the parent
    std::size_t item;        // which of its items (0 for a block)
  };
  std::string text;                // "burn1.tilt.amplitude"
  std::vector<Step> route;         // from MissionSettings down to the number's block
  const FieldSpec* field = nullptr;  // the number's key: kind, bound, integer limits

  double read(const MissionSettings& mission) const;
  void write(MissionSettings& mission, double value) const;
  // The suffix after the route's first item: "tilt.amplitude" for burn1.tilt.amplitude.
  std::string_view suffix() const;
  bool in_stage() const;           // under a stage of motion (route starts at `stages`)
  bool in_vehicle() const;         // under `vehicle`
  std::size_t stage_index() const;  // in_stage(): which stage
};

// The path of a list's item: its id in place of the list's key when it has one (stages.burn1 is
// burn1, vehicle.stages.first is vehicle.first), else LIST.N from 1. The walker names items so too.
std::string list_item_path(const std::string& list_path, const std::string* id, std::size_t index);

// Every number the table binds that `mission` has (optional ones only when present), in the
// table's order, each stage's before the next stage's.
std::vector<NumberPath> number_paths(const MissionSettings& mission);

// The number at `text`, if `mission` has one there.
std::optional<NumberPath> find_number_path(const MissionSettings& mission, std::string_view text);

}  // namespace ascent::loader

// A mission document after the shape checks: the values the field table allows, converted to SI,
// each with the path messages name it by, where it was written and how. Binding turns it into
// MissionSettings; the semantic checks point back into it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "loader/source.h"
#include "units/quantity.h"

namespace ascent::loader {

struct Checked {
  enum class Type { number, integer, text, block, list, boolean };
  Type type = Type::block;
  double number = 0.0;                      // number: SI
  std::optional<units::Kind> written_kind;  // number: the kind of the unit written; none for a bare number
  std::string written_unit;                 // number: the unit's name as written ("deg"); empty for a bare number
  std::string quantity_text;                // number: the string "<number> <unit>" as written; empty for a bare number
  // number of a kind the path beside it decides (optimize.vary's start, min, max): a unit that no
  // kind has, refused when binding knows the kind and so the units to list (block_reader.h of_kind).
  std::string unknown_unit;
  std::int64_t integer = 0;
  std::string text;                                      // text and choice
  bool boolean = false;                                  // boolean
  std::vector<std::pair<std::string, Checked>> members;  // block: the keys present (block map: as written)
  std::vector<Checked> items;                            // list
  std::string path;     // burn1.tilt.start, targets.1.guesses.2; empty for the mission itself
  Place place;          // where it was written (a block: where its mapping starts)
  Place key_place;      // a block's member: where its key was written (an override: the --set)
  std::string written;  // how `found` shows it: "\"135 s\"", "-0.001"

  const Checked* member(std::string_view key) const {
    for (const auto& [k, v] : members) {
      if (k == key) return &v;
    }
    return nullptr;
  }
};

}  // namespace ascent::loader

// Shared by binding and the semantic checks: reading a checked block with the table's defaults,
// and failing at a value.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "base/input_error.h"
#include "loader/checked.h"
#include "loader/field_table.h"

namespace ascent::loader {

// A checked block (or an absent one: every key then takes its default) read with its table entry.
class BlockReader {
 public:
  BlockReader(const Checked& block, const BlockSpec& spec) : BlockReader(&block, spec, block.path, block.place) {}

  const Checked* member(std::string_view key) const { return block_ ? block_->member(key) : nullptr; }
  BlockReader block(std::string_view key) const;
  double number(std::string_view key) const;
  std::int64_t integer(std::string_view key) const;
  std::string text(std::string_view key) const;
  bool boolean(std::string_view key) const;
  // A model field's value: its name (a plain one, or the `model` of its mapping), and the mapping
  // read with its own block's table entry (only when the value is a mapping).
  std::string model_name(std::string_view key) const;
  BlockReader model_block(std::string_view key) const;

  // The key's path, and where a message about it points: at its value, else at the block.
  std::string path_of(std::string_view key) const;
  Place place_of(std::string_view key) const;
  const std::string& path() const { return path_; }

 private:
  BlockReader(const Checked* block, const BlockSpec& spec, std::string path, Place place)
      : block_(block), spec_(&spec), path_(std::move(path)), place_(std::move(place)) {}
  const FieldSpec& field(std::string_view key) const;

  const Checked* block_;  // null: absent
  const BlockSpec* spec_;
  std::string path_;
  Place place_;  // the block's, or for an absent one its parent's

};

// Every number of `block` (the settings struct `spec` binds) from the file, or its default: the
// table names each key's member, so no binding code lists them again.
void bind_numbers(const BlockReader& r, const BlockSpec& spec, void* block);

[[noreturn]] inline void fail_semantic(const Place& place, const std::string& path, std::string found,
                                       std::string expected) {
  throw InputError(InputError::Kind::semantic, place.file, place.line, place.column, path, std::move(found),
                   std::move(expected));
}

[[noreturn]] inline void fail_semantic(const Checked& value, std::string found, std::string expected) {
  fail_semantic(value.place, value.path, std::move(found), std::move(expected));
}

// A quantity whose kind follows another field (a guess of the varied value's kind): written with
// a unit of another kind, it is wrong here. `like` names the field whose kind it takes.
double of_kind(const Checked& value, units::Kind kind, const std::string& like);

}  // namespace ascent::loader

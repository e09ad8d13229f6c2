#include "loader/block_reader.h"

#include <stdexcept>

#include "loader/yaml_scalar.h"

namespace ascent::loader {

const FieldSpec& BlockReader::field(std::string_view key) const {
  const FieldSpec* f = spec_->field(key);
  if (f == nullptr) throw std::logic_error("loader: " + std::string(spec_->name) + " has no key " + std::string(key));
  return *f;
}

BlockReader BlockReader::block(std::string_view key) const {
  const FieldSpec& f = field(key);
  if (f.block == nullptr) throw std::logic_error("loader: " + std::string(key) + " is not a block");
  const Checked* m = member(key);
  return m ? BlockReader(*m, *f.block) : BlockReader(nullptr, *f.block, path_of(key), place_);
}

double BlockReader::number(std::string_view key) const {
  if (const Checked* m = member(key)) return m->number;
  const FieldSpec& f = field(key);
  if (!f.default_number) throw std::logic_error("loader: " + path_of(key) + " has no default number");
  return *f.default_number;
}

std::int64_t BlockReader::integer(std::string_view key) const {
  if (const Checked* m = member(key)) return m->integer;
  const FieldSpec& f = field(key);
  if (!f.default_integer) throw std::logic_error("loader: " + path_of(key) + " has no default integer");
  return *f.default_integer;
}

std::string BlockReader::text(std::string_view key) const {
  if (const Checked* m = member(key)) return m->text;
  const FieldSpec& f = field(key);
  if (!f.default_text) throw std::logic_error("loader: " + path_of(key) + " has no default text");
  return std::string(*f.default_text);
}

bool BlockReader::boolean(std::string_view key) const {
  if (const Checked* m = member(key)) return m->boolean;
  const FieldSpec& f = field(key);
  if (!f.default_boolean) throw std::logic_error("loader: " + path_of(key) + " has no default boolean");
  return *f.default_boolean;
}

std::string BlockReader::model_name(std::string_view key) const {
  const Checked* m = member(key);
  if (m && m->type == Checked::Type::block) return m->member("model")->text;
  return text(key);
}

BlockReader BlockReader::model_block(std::string_view key) const {
  const Checked* m = member(key);
  if (m == nullptr || m->type != Checked::Type::block) throw std::logic_error("loader: " + path_of(key) + " is not a mapping");
  const BlockSpec* variant = model_variant(field(key), m->member("model")->text);
  if (variant == nullptr) throw std::logic_error("loader: " + path_of(key) + " names no model of the table");
  return BlockReader(*m, *variant);
}

std::string BlockReader::path_of(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

double of_kind(const Checked& value, units::Kind kind, const std::string& like) {
  if (!value.unknown_unit.empty()) {
    const auto& noun = units::info(kind).noun;
    fail_semantic(value, value.written + " (unknown unit " + quote_for_message(value.unknown_unit) + ")",
                  std::string(noun) + " like " + like + units::expected_text(kind).substr(noun.size()));
  }
  if (value.written_kind && *value.written_kind != kind) {
    // A unit name two kinds share ("6 g") was read as the first kind's: read it as this kind's.
    const units::QuantityText q = units::read_quantity(value.quantity_text, kind);
    if (q.problem == units::QuantityText::Problem::none && q.kind == kind) return q.si;
    const auto& noun = units::info(kind).noun;
    fail_semantic(value, value.written + " (" + std::string(units::info(*value.written_kind).noun) + ")",
                  std::string(noun) + " like " + like + units::expected_text(kind).substr(noun.size()));
  }
  return value.number;
}

Place BlockReader::place_of(std::string_view key) const {
  if (const Checked* m = member(key)) return m->place;
  return place_;
}

void bind_numbers(const BlockReader& r, const BlockSpec& spec, void* block) {
  for (const FieldSpec& f : spec.fields) {
    if (f.number.set == nullptr) continue;
    if (f.type == FieldType::integer) {
      if (r.member(f.key) || f.default_integer) f.number.set(block, static_cast<double>(r.integer(f.key)));
    } else if (r.member(f.key) || f.default_number) {
      f.number.set(block, r.number(f.key));
    }
  }
}

}  // namespace ascent::loader

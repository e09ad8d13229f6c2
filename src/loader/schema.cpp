// mission_schema_json(): the field table printed as JSON Schema (draft 7). Blocks become
// definitions; quantities are "a number (SI) or a string <number> <unit>" with the units of their
// kind spelled out in a pattern; every block forbids keys it does not list.
#include <vector>

#include "base/json_writer.h"
#include "loader/field_table.h"
#include "loader/load_mission.h"

namespace ascent {

namespace {

using loader::BlockSpec;
using loader::FieldSpec;
using loader::FieldType;
using loader::KindFrom;

std::string ref(const BlockSpec& block) { return "#/definitions/" + std::string(block.name); }

// The blocks reachable from the root, each once, in the order the table first names them.
void collect(const BlockSpec& block, std::vector<const BlockSpec*>& out) {
  for (const auto& f : block.fields) {
    std::vector<const BlockSpec*> below = f.variants;
    // A node table's pair is written in place, as an array of two (write_field).
    if (f.block != nullptr && f.type != FieldType::node_table) below.insert(below.begin(), f.block);
    for (const auto& alternative : f.alternatives) {  // either: a block among its shapes
      if (alternative.block != nullptr) below.push_back(alternative.block);
    }
    for (const BlockSpec* child : below) {
      bool seen = false;
      for (const BlockSpec* b : out) seen = seen || b == child;
      if (seen) continue;
      out.push_back(child);
      collect(*child, out);
    }
  }
}

void write_quantity_type(JsonWriter& w, const FieldSpec& f) {
  std::vector<units::Kind> kinds;
  if (f.kind_from == KindFrom::fixed) {
    if (f.unit == units::Kind::dimensionless) {
      w.key("type").value("number");
      return;
    }
    kinds.push_back(f.unit);
  } else {
    // The kind follows another field, which a schema cannot follow: any unit of any kind.
    for (const auto& k : units::all_kinds()) {
      if (!k.units.empty()) kinds.push_back(k.kind);
    }
  }
  w.key("oneOf").begin_array();
  w.begin_object().key("type").value("number").end_object();
  w.begin_object().key("type").value("string").key("pattern").value(units::quantity_pattern(kinds)).end_object();
  w.end_array();
}

void write_default(JsonWriter& w, const FieldSpec& f) {
  if (f.default_number) w.key("default").value(*f.default_number);
  if (f.default_integer) w.key("default").value(*f.default_integer);
  if (f.default_text) w.key("default").value(*f.default_text);
  if (f.default_boolean) w.key("default").value(*f.default_boolean);
}

void write_field(JsonWriter& w, const FieldSpec& f) {
  w.begin_object();
  std::string description(f.description);
  if (!f.default_words.empty()) description += " Default: " + std::string(f.default_words) + ".";
  w.key("description").value(description);
  switch (f.type) {
    case FieldType::quantity:
      write_quantity_type(w, f);
      break;
    case FieldType::quantity_list:
      w.key("type").value("array");
      w.key("minItems").value(f.count == 0 ? 1 : f.count);  // count 0: one or more
      if (f.count > 0) w.key("maxItems").value(f.count);
      w.key("items").begin_object();
      write_quantity_type(w, f);
      w.end_object();
      break;
    case FieldType::text_list:
      w.key("type").value("array");
      w.key("minItems").value(1);
      w.key("items").begin_object().key("type").value("string");
      if (!f.pattern.empty()) w.key("pattern").value(f.pattern);
      w.end_object();
      break;
    case FieldType::either:
      // The shapes differ (scalar, list, mapping), so at most one alternative matches: anyOf.
      w.key("anyOf").begin_array();
      for (const auto& alternative : f.alternatives) write_field(w, alternative);
      w.end_array();
      break;
    case FieldType::integer:
      w.key("type").value("integer");
      w.key("minimum").value(f.minimum);
      w.key("maximum").value(f.maximum);
      break;
    case FieldType::text:
      w.key("type").value("string");
      if (!f.pattern.empty()) w.key("pattern").value(f.pattern);
      if (f.max_length > 0) w.key("maxLength").value(f.max_length);
      if (!f.excluded.empty()) {
        w.key("not").begin_object().key("enum").begin_array();
        for (auto word : f.excluded) w.value(word);
        w.end_array().end_object();
      }
      break;
    case FieldType::choice:
      w.key("enum").begin_array();
      for (auto c : f.choices) w.value(c);
      w.end_array();
      break;
    case FieldType::block:
      // Siblings of $ref are ignored in draft 7: allOf keeps this field's description.
      w.key("allOf").begin_array().begin_object().key("$ref").value(ref(*f.block)).end_object().end_array();
      break;
    case FieldType::block_list:
      w.key("type").value("array");
      if (f.min_items > 0) w.key("minItems").value(f.min_items);
      w.key("items").begin_object().key("$ref").value(ref(*f.block)).end_object();
      break;
    case FieldType::boolean:
      w.key("type").value("boolean");
      break;
    case FieldType::node_table:
      w.key("type").value("array");
      w.key("minItems").value(f.min_items);
      w.key("items").begin_object();
      w.key("type").value("array").key("minItems").value(f.block->fields.size()).key("maxItems").value(f.block->fields.size());
      w.key("items").begin_array();
      for (const FieldSpec& element : f.block->fields) {
        w.begin_object().key("description").value(element.description);
        write_quantity_type(w, element);
        w.end_object();
      }
      w.end_array();
      w.key("additionalItems").value(false);
      w.end_object();
      break;
    case FieldType::model:
      // A name, or one of the mappings (told apart by the enum of their `model` key).
      w.key("oneOf").begin_array();
      w.begin_object().key("enum").begin_array();
      for (auto c : f.choices) w.value(c);
      w.end_array().end_object();
      for (const BlockSpec* v : f.variants) w.begin_object().key("$ref").value(ref(*v)).end_object();
      w.end_array();
      break;
    case FieldType::block_map:
      w.key("type").value("object");
      w.key("propertyNames").begin_object().key("pattern").value(f.pattern).end_object();
      w.key("additionalProperties").begin_object().key("$ref").value(ref(*f.block)).end_object();
      break;
  }
  write_default(w, f);
  w.end_object();
}

void write_required_alternatives(JsonWriter& w, const char* keyword, const std::vector<std::string_view>& keys) {
  if (keys.empty()) return;
  w.key(keyword).begin_array();
  for (auto k : keys) w.begin_object().key("required").begin_array().value(k).end_array().end_object();
  w.end_array();
}

// The members of a block's schema object (the caller opens and closes it).
void write_block(JsonWriter& w, const BlockSpec& block) {
  w.key("description").value(block.description);
  w.key("type").value("object");
  w.key("properties").begin_object();
  for (const auto& f : block.fields) {
    w.key(f.key);
    write_field(w, f);
  }
  w.end_object();
  if (block.has_required_field()) {
    w.key("required").begin_array();
    for (const auto& f : block.fields) {
      if (f.is_required) w.value(f.key);
    }
    w.end_array();
  }
  w.key("additionalProperties").value(false);
  write_required_alternatives(w, "oneOf", block.exactly_one_of);
  write_required_alternatives(w, "anyOf", block.at_least_one_of);
  if (!block.never_together.empty()) {
    w.key("allOf").begin_array();
    for (const auto& [a, b] : block.never_together) {
      w.begin_object().key("not").begin_object().key("required").begin_array().value(a).value(b).end_array();
      w.end_object().end_object();
    }
    w.end_array();
  }
}

}  // namespace

std::string mission_schema_json() {
  const BlockSpec& root = loader::mission_block();
  std::vector<const BlockSpec*> definitions;
  collect(root, definitions);

  JsonWriter w;
  w.begin_object();
  w.key("$schema").value("http://json-schema.org/draft-07/schema#");
  w.key("title").value("ascent mission");
  write_block(w, root);
  w.key("definitions").begin_object();
  for (const BlockSpec* block : definitions) {
    w.key(block->name).begin_object();
    write_block(w, *block);
    w.end_object();
  }
  w.end_object();
  w.end_object();
  return w.str();
}

}  // namespace ascent

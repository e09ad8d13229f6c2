#include "loader/walk.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <fmt/format.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/node/convert.h>
#include <yaml-cpp/node/detail/impl.h>
#include <yaml-cpp/node/impl.h>
#include <yaml-cpp/node/iterator.h>

#include "base/input_error.h"
#include "loader/field_table.h"
#include "loader/number_paths.h"
#include "loader/suggest.h"
#include "loader/yaml_scalar.h"

namespace ascent::loader {

namespace {

// A node and the text it came from (the mission file, or a --set value).
struct At {
  YAML::Node node;
  const Source* source;
};

struct Entry {
  std::string key;
  Place key_place;
  At value;
};

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string listed(const std::vector<std::string_view>& words, std::string_view last_joiner = ", ") {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += (i + 1 == words.size()) ? last_joiner : ", ";
    out += words[i];
  }
  return out;
}

[[noreturn]] void fail(InputError::Kind kind, const Place& place, const std::string& path, std::string found,
                       std::string expected) {
  throw InputError(kind, place.file, place.line, place.column, path, std::move(found), std::move(expected));
}

constexpr auto kSyntax = InputError::Kind::syntax;
constexpr auto kShape = InputError::Kind::shape;

class Walker {
 public:
  explicit Walker(Overrides& overrides) : overrides_(overrides) {}

  Checked block(const At& at, const BlockSpec& spec, const std::string& path, const Place& fallback) {
    const Place here = place_of(at, fallback);
    check_tag(at, path, here);
    if (!at.node.IsMap()) fail(kShape, here, path, describe_node(at), expected_text(spec));
    const std::vector<Entry> entries = mapping_entries(at, path, here, [&](const Entry& e) {
      if (spec.field(e.key) == nullptr) unknown_key(spec, e, path);
    });

    Checked out;
    out.type = Checked::Type::block;
    out.path = path;
    out.place = here;
    for (const auto& field : spec.fields) {
      const std::string field_path = join(path, field.key);
      overrides_.offer(field_path);
      std::optional<At> value;
      Place key_place = here;
      for (const auto& e : entries) {
        if (e.key == field.key) {
          value = e.value;
          key_place = e.key_place;
        }
      }
      if (auto o = overrides_.take(field_path)) {
        if (field.key == spec.named_by) {
          fail(kShape, o->source->whole(), field_path, "an override of the " + std::string(field.key) + " that names "
               + path, "a path to a value (ids name the paths, so --set cannot change them)");
        }
        value = At{o->node, o->source};
        key_place = o->source->whole();
      } else if (!value) {
        value = implied_block(field, field_path);
      }
      if (!value) {
        if (field.is_required) fail(kShape, here, field_path, "nothing (the key is missing)", expected_text(field));
        offer_absent(field, field_path);
        continue;
      }
      out.members.emplace_back(std::string(field.key), walk_value(*value, field, field_path, key_place));
      out.members.back().second.key_place = key_place;
    }
    check_constraints(spec, out);
    return out;
  }

 private:
  Place place_of(const At& at, const Place& fallback) const {
    if (!at.source->positioned()) return at.source->whole();
    const auto& mark = at.node.Mark();
    if (mark.pos < 0) return fallback;
    // An empty value ("description:" and nothing after it) is a null that yaml-cpp marks at the
    // next token, often lines below: name the key instead. A null written out (~, null) is where
    // it was written.
    if (at.node.IsNull() && !written_null_at(at.source->text(), static_cast<std::size_t>(mark.pos))) return fallback;
    return at.source->place(mark);
  }

  // The plain scalar that starts at `pos`, resolved as every scalar is (yaml_scalar.h): a null
  // spelled out, or nothing there.
  static bool written_null_at(const std::string& text, std::size_t pos) {
    const std::size_t end = std::min(text.find_first_of(" \t\r\n,]}#", pos), text.size());
    const std::string token = text.substr(pos, end - pos);
    return !token.empty() && resolve_scalar(token, true).type == Scalar::Type::null_value;
  }

  // yaml-cpp reports "?" for plain scalars and untagged collections, "!" for quoted and block
  // scalars, "" for nulls; anything else was written as an explicit tag.
  void check_tag(const At& at, const std::string& path, const Place& here) const {
    const std::string& tag = at.node.Tag();
    if (tag.empty() || tag == "?" || tag == "!") return;
    std::string shown = tag;
    const std::string core = "tag:yaml.org,2002:";
    if (shown.compare(0, core.size(), core) == 0) shown = "!!" + shown.substr(core.size());
    fail(kSyntax, here, path, "the tag " + quote_for_message(shown), "a value without a tag (YAML tags are not supported)");
  }

  std::string describe_node(const At& at) const {
    switch (at.node.Type()) {
      case YAML::NodeType::Map: return "a mapping";
      case YAML::NodeType::Sequence: return "a list";
      case YAML::NodeType::Scalar: return describe(resolve_scalar(at.node.Scalar(), at.node.Tag() == "?"));
      default: return "no value";
    }
  }

  // The scalar at `at`; a collection where a scalar belongs is a shape error.
  Scalar scalar(const At& at, const std::string& path, const Place& here, const std::string& expected) const {
    check_tag(at, path, here);
    if (at.node.IsMap() || at.node.IsSequence()) fail(kShape, here, path, describe_node(at), expected);
    if (!at.node.IsScalar()) return resolve_scalar("", true);
    return resolve_scalar(at.node.Scalar(), at.node.Tag() == "?");
  }

  // The mapping's entries in file order. `check_key` sees each key as it comes, so an unknown key
  // stops the walk before the rest of a huge mapping is read; duplicates are found by hashing.
  template <class CheckKey>
  std::vector<Entry> mapping_entries(const At& at, const std::string& path, const Place& here,
                                     const CheckKey& check_key) const {
    std::vector<Entry> entries;
    std::unordered_map<std::string, std::size_t> seen;
    for (auto it = at.node.begin(); it != at.node.end(); ++it) {
      const At key{it->first, at.source};
      const Place key_place = place_of(key, here);
      check_tag(key, path, key_place);
      if (key.node.IsMap() || key.node.IsSequence()) {
        fail(kShape, key_place, path, describe_node(key) + " as a key", "a string as the key");
      }
      const std::string text = key.node.IsScalar() ? key.node.Scalar() : "";
      if (text == "<<" && key.node.Tag() == "?") {
        fail(kSyntax, key_place, path, "the merge key <<", "each key written out (merge keys are not supported)");
      }
      if (const auto first = seen.find(text); first != seen.end()) {
        const Place& first_place = entries[first->second].key_place;
        const std::string where = first_place.line > 0 ? fmt::format(" (first at line {})", first_place.line) : "";
        fail(kSyntax, key_place, path, "the key " + quote_for_message(text) + " a second time" + where,
             "each key once in a mapping");
      }
      seen.emplace(text, entries.size());
      entries.push_back(Entry{text, key_place, At{it->second, at.source}});
      check_key(entries.back());
    }
    return entries;
  }

  [[noreturn]] void unknown_key(const BlockSpec& spec, const Entry& e, const std::string& path) const {
    std::vector<std::string> keys;
    for (const auto& f : spec.fields) keys.emplace_back(f.key);
    std::string expected = "one of " + spec.key_list();
    if (const auto guess = nearest(e.key, keys)) expected += " (did you mean " + *guess + "?)";
    if (!spec.unknown_key_hint.empty()) expected += " " + std::string(spec.unknown_key_hint);
    // The key goes into `found`, quoted: it is the user's text, not a path of the mission.
    fail(kShape, e.key_place, path, "an unknown key " + quote_for_message(e.key), expected);
  }

  // A block the file lacks but a --set below it implies: created empty when it needs nothing
  // (environment, integrator), an error naming the way to create it otherwise (tilt).
  std::optional<At> implied_block(const FieldSpec& field, const std::string& field_path) const {
    if (field.type != FieldType::block) return std::nullopt;
    const auto below = overrides_.first_below(field_path);
    if (!below) return std::nullopt;
    if (field.block->has_required_field()) {
      std::string required;
      for (const auto& f : field.block->fields) {
        if (f.is_required) required += (required.empty() ? "" : ", ") + std::string(f.key) + ": ...";
      }
      fail(kShape, overrides_.command_line().whole(), *below,
           fmt::format("no {} block to set it in ({} is missing)", field.key, field_path),
           fmt::format("the block created whole, with every required key: --set '{}={{{}}}'", field_path, required));
    }
    return At{YAML::Node(YAML::NodeType::Map), &overrides_.command_line()};
  }

  // The paths of a block that is absent stay valid --set targets for suggestions.
  void offer_absent(const FieldSpec& field, const std::string& field_path) {
    if (field.type != FieldType::block) return;
    for (const auto& f : field.block->fields) {
      overrides_.offer(join(field_path, f.key));
      offer_absent(f, join(field_path, f.key));
    }
  }

  void check_constraints(const BlockSpec& spec, const Checked& out) const {
    std::vector<const Checked*> present;
    for (auto key : spec.exactly_one_of) {
      if (const Checked* m = out.member(key)) present.push_back(m);
    }
    if (!spec.exactly_one_of.empty() && present.size() != 1) {
      if (present.empty()) {
        fail(kShape, out.place, out.path, "no " + listed(spec.exactly_one_of, " or "),
             "exactly one of " + listed(spec.exactly_one_of, " or "));
      }
      const auto key = [&](const Checked* c) { return c->path.substr(c->path.rfind('.') + 1); };
      fail(kShape, present[1]->place, present[1]->path, "both " + key(present[0]) + " and " + key(present[1]),
           "exactly one of " + listed(spec.exactly_one_of, " or "));
    }
    for (const auto& [a, b] : spec.never_together) {
      const Checked* first = out.member(a);
      const Checked* second = out.member(b);
      if (first == nullptr || second == nullptr) continue;
      // At the key written later, which is the one a reader adds to a mission that had the other.
      const auto at = [](const Checked* c) { return std::make_pair(c->key_place.line, c->key_place.column); };
      if (at(second) < at(first)) std::swap(first, second);
      const auto key = [&](const Checked* c) { return c->path.substr(c->path.rfind('.') + 1); };
      fail(kShape, second->key_place, second->path, "both " + key(first) + " and " + key(second),
           fmt::format("{} or {}, not both: {}", a, b, spec.never_together_why));
    }
    bool any = spec.at_least_one_of.empty();
    for (auto key : spec.at_least_one_of) any = any || out.member(key) != nullptr;
    if (!any) {
      fail(kShape, out.place, out.path, "no " + listed(spec.at_least_one_of, " or "),
           "at least one of " + listed(spec.at_least_one_of, " or "));
    }
  }

  Checked walk_value(const At& at, const FieldSpec& field, const std::string& path, const Place& key_place) {
    switch (field.type) {
      case FieldType::quantity: return quantity(at, field, path, key_place);
      case FieldType::quantity_list: return quantity_list(at, field, path, key_place);
      case FieldType::integer: return integer(at, field, path, key_place);
      case FieldType::text: return text(at, field, path, key_place);
      case FieldType::choice: return choice(at, field, path, key_place);
      case FieldType::block: return block(at, *field.block, path, key_place);
      case FieldType::block_list: return block_list(at, field, path, key_place);
      case FieldType::block_map: return block_map(at, field, path, key_place);
      case FieldType::text_list: return text_list(at, field, path, key_place);
      case FieldType::either: return either(at, field, path, key_place);
      case FieldType::boolean: return boolean(at, field, path, key_place);
      case FieldType::model: return model(at, field, path, key_place);
      case FieldType::node_table: return node_table(at, field, path, key_place);
    }
    throw std::logic_error("walker: unknown field type");
  }

  // The alternative of the value's shape; a shape none takes is an error listing them all.
  Checked either(const At& at, const FieldSpec& field, const std::string& path, const Place& fallback) {
    const Place here = place_of(at, fallback);
    check_tag(at, path, here);
    const FieldType shape = at.node.IsSequence() ? FieldType::quantity_list
                            : at.node.IsMap()    ? FieldType::block
                                                 : FieldType::quantity;
    const FieldSpec* alternative = alternative_for(field, shape);
    if (alternative == nullptr) fail(kShape, here, path, describe_node(at), expected_text(field));
    return walk_value(at, *alternative, path, fallback);
  }

  Checked text_list(const At& at, const FieldSpec& field, const std::string& path, const Place& fallback) const {
    const Place here = place_of(at, fallback);
    check_tag(at, path, here);
    if (!at.node.IsSequence()) fail(kShape, here, path, describe_node(at), expected_text(field));
    if (at.node.size() == 0) fail(kShape, here, path, "an empty list", expected_text(field));
    FieldSpec element = field;
    element.type = FieldType::text;
    Checked out = leaf(Checked::Type::list, path, here, "");
    for (auto it = at.node.begin(); it != at.node.end(); ++it) {
      const std::string item_path = join(path, std::to_string(out.items.size() + 1));
      out.items.push_back(text(At{*it, at.source}, element, item_path, here));
    }
    out.written = written_list(out);
    return out;
  }

  // A table of [time, angle] nodes. Node N is named PATH.N, the path of its angle, which is also
  // where a --set of that angle is taken.
  Checked node_table(const At& at, const FieldSpec& field, const std::string& path, const Place& fallback) {
    const Place here = place_of(at, fallback);
    check_tag(at, path, here);
    if (!at.node.IsSequence()) fail(kShape, here, path, describe_node(at), expected_text(field));
    if (at.node.size() < field.min_items) {
      const char* row = field.rows_are_paths ? "node" : "row";
      fail(kShape, here, path, at.node.size() == 0 ? std::string("an empty list")
                                                : fmt::format("a list of {} {}{}", at.node.size(), row, at.node.size() == 1 ? "" : "s"),
           expected_text(field));
    }
    Checked out = leaf(Checked::Type::list, path, here, "");
    for (auto it = at.node.begin(); it != at.node.end(); ++it) {
      out.items.push_back(node(At{*it, at.source}, field, join(path, std::to_string(out.items.size() + 1)), here));
    }
    out.written = written_list(out);
    return out;
  }

  // One row of a node_table: a value per field of its block. An attitude node [time, angle] is the
  // path of its angle, where a --set of it is taken; a wind row is no path.
  Checked node(const At& at, const FieldSpec& table, const std::string& path, const Place& fallback) {
    const Place here = place_of(at, fallback);
    check_tag(at, path, here);
    const std::vector<FieldSpec>& fields = table.block->fields;
    const std::string expected = fmt::format("{} {}: {}", table.rows_are_paths ? "a node" : "a row",
                                             row_keys(*table.block), row_units(*table.block));
    if (!at.node.IsSequence()) fail(kShape, here, path, describe_node(at), expected);
    if (at.node.size() != fields.size()) fail(kShape, here, path, fmt::format("a list of {} values", at.node.size()), expected);
    Checked out = leaf(Checked::Type::list, path, here, "");
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (table.rows_are_paths && i == 1) {
        overrides_.offer(path);
        if (auto o = overrides_.take(path)) {
          out.items.push_back(quantity(At{o->node, o->source}, fields[i], path, o->source->whole()));
          continue;
        }
      }
      out.items.push_back(quantity(At{at.node[i], at.source}, fields[i], path, here));
    }
    out.written = written_list(out);
    return out;
  }

  // How a message shows a list it found: its items as they were shown, in brackets.
  static std::string written_list(const Checked& list) {
    std::string shown = "[";
    for (const Checked& item : list.items) shown += (shown.size() > 1 ? ", " : "") + item.written;
    return shown + "]";
  }

  Checked leaf(Checked::Type type, const std::string& path, const Place& here, std::string written) const {
    Checked out;
    out.type = type;
    out.path = path;
    out.place = here;
    out.written = std::move(written);
    return out;
  }

  Checked quantity(const At& at, const FieldSpec& field, const std::string& path, const Place& fallback) const {
    const Place here = place_of(at, fallback);
    const std::string expected = expected_text(field);
    const Scalar s = scalar(at, path, here, expected);
    Checked out = leaf(Checked::Type::number, path, here, describe(s));
    if (s.type == Scalar::Type::integer || s.type == Scalar::Type::floating) {
      if (s.out_of_range || !std::isfinite(s.number)) fail(kShape, here, path, describe(s), expected);
      out.number = s.number;
      return out;
    }
    if (s.type != Scalar::Type::string) fail(kShape, here, path, describe(s), expected);
    // A unit name two kinds share (g) means the fixed kind's unit; a kind that follows another
    // field is decided when binding, which reads `quantity_text` again (block_reader.h of_kind).
    const auto preferred = field.kind_from == KindFrom::fixed ? std::optional<units::Kind>(field.unit) : std::nullopt;
    const auto q = units::read_quantity(s.text, preferred);
    using Problem = units::QuantityText::Problem;
    switch (q.problem) {
      case Problem::none:
        // A kind taken from another field is checked when binding, where that field is known.
        if (field.kind_from == KindFrom::fixed && q.kind != field.unit) {
          fail(kShape, here, path, describe(s, units::info(q.kind).noun), expected);
        }
        out.number = q.si;
        out.written_kind = q.kind;
        out.written_unit = std::string(q.unit->name);
        out.quantity_text = s.text;
        return out;
      case Problem::no_unit:
        fail(kShape, here, path, describe(s, "a quoted string: a number needs no quotes, a quantity needs a unit"),
             expected);
      case Problem::unknown_unit:
        // Of a kind that follows a path: only binding knows the kind, so it lists its units.
        if (field.kind_from == KindFrom::path_value) {
          out.unknown_unit = q.unit_text;
          out.quantity_text = s.text;
          return out;
        }
        fail(kShape, here, path, describe(s, "unknown unit " + quote_for_message(q.unit_text)), expected);
      case Problem::out_of_range:
        fail(kShape, here, path, describe(s, "beyond the range of a double"), expected);
      case Problem::no_number:
        break;
    }
    fail(kShape, here, path, describe(s), expected);
  }

  Checked quantity_list(const At& at, const FieldSpec& field, const std::string& path, const Place& fallback) const {
    const Place here = place_of(at, fallback);
    check_tag(at, path, here);
    if (!at.node.IsSequence()) fail(kShape, here, path, describe_node(at), expected_text(field));
    if (field.count == 0 ? at.node.size() == 0 : at.node.size() != field.count) {
      fail(kShape, here, path, at.node.size() == 0 ? std::string("an empty list") : fmt::format("a list of {} values", at.node.size()),
           expected_text(field));
    }
    FieldSpec element = field;
    element.type = FieldType::quantity;
    Checked out = leaf(Checked::Type::list, path, here, "");
    for (auto it = at.node.begin(); it != at.node.end(); ++it) {
      const std::string item_path = join(path, std::to_string(out.items.size() + 1));
      out.items.push_back(quantity(At{*it, at.source}, element, item_path, here));
    }
    out.written = written_list(out);
    return out;
  }

  Checked integer(const At& at, const FieldSpec& field, const std::string& path, const Place& fallback) const {
    const Place here = place_of(at, fallback);
    const std::string expected = expected_text(field);
    const Scalar s = scalar(at, path, here, expected);
    std::optional<std::int64_t> value;
    if (s.type == Scalar::Type::integer) {
      value = s.integer;
    } else if (s.type == Scalar::Type::floating && std::isfinite(s.number) && s.number == std::floor(s.number) &&
               std::fabs(s.number) < 9.0e18) {
      // JSON Schema's "integer" takes 40.0 too; so does the loader, to agree with it.
      value = static_cast<std::int64_t>(s.number);
    }
    if (!value || *value < field.minimum || *value > field.maximum) fail(kShape, here, path, describe(s), expected);
    Checked out = leaf(Checked::Type::integer, path, here, describe(s));
    out.integer = *value;
    return out;
  }

  Checked text(const At& at, const FieldSpec& field, const std::string& path, const Place& fallback) const {
    const Place here = place_of(at, fallback);
    const std::string expected = expected_text(field);
    const Scalar s = scalar(at, path, here, expected);
    const bool number = s.type == Scalar::Type::integer || s.type == Scalar::Type::floating;
    if (s.type != Scalar::Type::string) fail(kShape, here, path, describe(s, number ? "a number" : ""), expected);
    if (field.matches != nullptr && !field.matches(s.text)) fail(kShape, here, path, describe(s), expected);
    for (auto word : field.excluded) {
      if (s.text == word) fail(kShape, here, path, describe(s, "a section name"), expected);
    }
    if (field.max_length > 0 && s.text.size() > field.max_length) {  // the pattern admits ASCII only
      fail(kShape, here, path, describe(s, fmt::format("{} characters", s.text.size())), expected);
    }
    Checked out = leaf(Checked::Type::text, path, here, describe(s));
    out.text = s.text;
    return out;
  }

  Checked choice(const At& at, const FieldSpec& field, const std::string& path, const Place& fallback) const {
    const Place here = place_of(at, fallback);
    std::string expected = expected_text(field);
    const Scalar s = scalar(at, path, here, expected);
    if (s.type == Scalar::Type::string) {
      for (auto c : field.choices) {
        if (s.text == c) {
          Checked out = leaf(Checked::Type::text, path, here, describe(s));
          out.text = s.text;
          return out;
        }
      }
      const std::vector<std::string> choices(field.choices.begin(), field.choices.end());
      if (const auto guess = nearest(s.text, choices)) expected += " (did you mean " + *guess + "?)";
    }
    fail(kShape, here, path, describe(s), expected);
  }

  Checked boolean(const At& at, const FieldSpec& field, const std::string& path, const Place& fallback) const {
    const Place here = place_of(at, fallback);
    const std::string expected = expected_text(field);
    const Scalar s = scalar(at, path, here, expected);
    if (s.type != Scalar::Type::boolean) fail(kShape, here, path, describe(s), expected);
    Checked out = leaf(Checked::Type::boolean, path, here, describe(s));
    out.boolean = s.boolean;
    return out;
  }

  // A model: a plain name (as a choice), or a mapping whose `model` key picks the block it is
  // checked against.
  Checked model(const At& at, const FieldSpec& field, const std::string& path, const Place& fallback) {
    if (!at.node.IsMap()) return choice(at, field, path, fallback);
    const Place here = place_of(at, fallback);
    check_tag(at, path, here);
    std::vector<std::string> names;
    for (const BlockSpec* v : field.variants) names.emplace_back(v->fields.front().choices.front());
    std::string expected = "one of";
    for (std::size_t i = 0; i < names.size(); ++i) expected += (i ? ", " : " ") + names[i];
    for (auto it = at.node.begin(); it != at.node.end(); ++it) {
      if (!it->first.IsScalar() || it->first.Scalar() != "model") continue;
      const At value{it->second, at.source};
      const Place value_place = place_of(value, here);
      const Scalar s = scalar(value, join(path, "model"), value_place, expected);
      if (s.type == Scalar::Type::string) {
        if (const BlockSpec* variant = model_variant(field, s.text)) return block(at, *variant, path, fallback);
        if (const auto guess = nearest(s.text, names)) expected += " (did you mean " + *guess + "?)";
      }
      fail(kShape, value_place, join(path, "model"), describe(s), expected + " (the models with parameters)");
    }
    fail(kShape, here, path, "a mapping without a model key", expected_text(field));
  }

  // A list item's path: its name (a stage's id) when it has a valid one, in place of the list's
  // own key (stages.burn1 is burn1, vehicle.stages.first is vehicle.first); else LIST.N.
  std::string item_path(const At& item, const BlockSpec& spec, const std::string& path, std::size_t index) const {
    const std::string numbered = list_item_path(path, nullptr, index);
    if (spec.named_by.empty() || !item.node.IsMap()) return numbered;
    const FieldSpec& naming = *spec.field(spec.named_by);
    for (auto it = item.node.begin(); it != item.node.end(); ++it) {
      if (!it->first.IsScalar() || it->first.Scalar() != spec.named_by || !it->second.IsScalar()) continue;
      const Scalar name = resolve_scalar(it->second.Scalar(), it->second.Tag() == "?");
      bool excluded = false;
      for (auto word : naming.excluded) excluded = excluded || name.text == word;
      if (name.type == Scalar::Type::string && naming.matches(name.text) && !excluded) {
        return list_item_path(path, &name.text, index);
      }
      break;
    }
    return numbered;
  }

  Checked block_list(const At& at, const FieldSpec& field, const std::string& path, const Place& fallback) {
    const Place here = place_of(at, fallback);
    check_tag(at, path, here);
    if (!at.node.IsSequence()) fail(kShape, here, path, describe_node(at), expected_text(field));
    if (at.node.size() < field.min_items) {
      fail(kShape, here, path, "an empty list", expected_text(field));
    }
    Checked out = leaf(Checked::Type::list, path, here, "");
    for (auto it = at.node.begin(); it != at.node.end(); ++it) {
      const At item{*it, at.source};
      out.items.push_back(block(item, *field.block, item_path(item, *field.block, path, out.items.size()), here));
    }
    return out;
  }

  Checked block_map(const At& at, const FieldSpec& field, const std::string& path, const Place& fallback) {
    const Place here = place_of(at, fallback);
    check_tag(at, path, here);
    if (!at.node.IsMap()) fail(kShape, here, path, describe_node(at), expected_text(field));
    Checked out = leaf(Checked::Type::block, path, here, "");
    const auto entries = mapping_entries(at, path, here, [&](const Entry& e) {
      if (!field.matches(e.key)) {
        fail(kShape, e.key_place, path, "the key " + quote_for_message(e.key),
             std::string(field.noun) + " matching " + field.pattern.substr(1, field.pattern.size() - 2));
      }
    });
    for (const auto& e : entries) {
      out.members.emplace_back(e.key, block(e.value, *field.block, join(path, e.key), e.key_place));
    }
    return out;
  }

  Overrides& overrides_;
};

}  // namespace

Checked walk_block(const YAML::Node& root, const Source& file, const BlockSpec& spec) {
  Overrides none({});
  Walker walker(none);
  return walker.block(At{root, &file}, spec, "", file.place(0));
}

Checked walk_mission(const YAML::Node& root, const Source& file, Overrides& overrides) {
  Walker walker(overrides);
  Checked mission = walker.block(At{root, &file}, mission_block(), "", file.place(0));
  overrides.check_all_taken();
  return mission;
}

}  // namespace ascent::loader

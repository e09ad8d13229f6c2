#include "loader/mission_yaml.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "loader/field_table.h"
#include "loader/resolved_tree.h"
#include "loader/yaml_scalar.h"

namespace ascent {
namespace loader {
namespace {

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_word_char(char c) {
  return is_letter(c) || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-' || c == '/';
}

// Plain scalars other readers take for booleans or nulls: YAML 1.2's, and YAML 1.1's (PyYAML,
// which the plotting and docs scripts use) yes/no/on/off. The loader itself reads these as
// strings, but a file that means the same to every reader needs no explanation.
bool is_reserved_word(std::string_view t) {
  static constexpr std::string_view kWords[] = {
      "y",   "Y",   "yes",  "Yes",  "YES",  "n",     "N",     "no",    "No",   "NO",   "on",   "On",
      "ON",  "off", "Off",  "OFF",  "true", "True",  "TRUE",  "false", "False", "FALSE", "null", "Null",
      "NULL"};
  for (std::string_view w : kWords) {
    if (t == w) return true;
  }
  return false;
}

bool plain_is_safe(std::string_view t) {
  if (t.empty() || !is_letter(t.front()) || is_reserved_word(t)) return false;
  for (char c : t) {
    if (!is_word_char(c)) return false;
  }
  // Starting with a letter it cannot be a number; asked anyway, so the rule stays the loader's.
  return resolve_scalar(std::string(t), true).type == Scalar::Type::string;
}

// One UTF-8 sequence at `i`: its code point and length. The loader admits only well-formed UTF-8
// (loader/source.cpp), so a stray byte cannot come from a mission; it is shown as U+FFFD.
std::pair<char32_t, std::size_t> code_point_at(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return {lead, 1};
  const std::size_t length = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 0;
  if (length == 0 || i + length > s.size()) return {0xFFFD, 1};
  char32_t code = lead & (0x7F >> length);
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return {0xFFFD, 1};
    code = (code << 6) | (byte(i + k) & 0x3F);
  }
  return {code, length};
}

// Double-quoted, every character the loader would refuse raw (controls, DEL, C1) or a YAML
// reader would take for a line break (NEL, U+2028, U+2029) or a byte order mark escaped.
std::string double_quoted(std::string_view text) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size();) {
    const auto [code, length] = code_point_at(text, i);
    switch (code) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (code < 0x20 || (code >= 0x7F && code <= 0x9F)) {
          out += fmt::format("\\x{:02X}", static_cast<unsigned>(code));
        } else if (code == 0x2028 || code == 0x2029 || code == 0xFEFF || code == 0xFFFE || code == 0xFFFF) {
          out += fmt::format("\\u{:04X}", static_cast<unsigned>(code));
        } else {
          out.append(text.substr(i, length));
        }
    }
    i += length;
  }
  return out + "\"";
}

std::string scalar_text(const Checked& c) {
  switch (c.type) {
    case Checked::Type::number: return yaml_number(c.number);
    case Checked::Type::integer: return fmt::format("{}", c.integer);
    case Checked::Type::text: return yaml_string(c.text);
    case Checked::Type::boolean: return c.boolean ? "true" : "false";
    case Checked::Type::block:
    case Checked::Type::list: break;
  }
  throw std::logic_error("mission yaml: a collection where a scalar belongs");
}

bool is_scalar(const Checked& c) { return c.type != Checked::Type::block && c.type != Checked::Type::list; }

// A scalar, or a list of them (an attitude table's nodes are lists of two), in flow style.
std::string flow_text(const Checked& c) {
  if (c.type != Checked::Type::list) return scalar_text(c);
  std::string items;
  for (const Checked& item : c.items) items += (items.empty() ? "" : ", ") + flow_text(item);
  return "[" + items + "]";
}

class YamlWriter {
 public:
  // The members of `c` at `indent`, in the order of `spec`'s fields.
  void block(const Checked& c, const BlockSpec& spec, std::size_t indent) {
    // A key the table lacks is a bug in the tree, not something to drop silently.
    for (const auto& [key, value] : c.members) {
      if (spec.field(key) == nullptr) throw std::logic_error("mission yaml: " + std::string(spec.name) + " has no key " + key);
    }
    for (const FieldSpec& field : spec.fields) {
      const Checked* value = c.member(field.key);
      if (value == nullptr) continue;
      if (indent == 0) {
        // A blank line around each top-level section of several lines, as the shipped missions
        // have them; name and description stay together.
        YamlWriter section;
        section.member(field.key, *value, field, 0);
        const bool several_lines = section.out_.find('\n') + 1 < section.out_.size();
        if ((several_lines || previous_had_several_lines_) && !out_.empty()) out_ += '\n';
        previous_had_several_lines_ = several_lines;
        out_ += section.out_;
      } else {
        member(field.key, *value, field, indent);
      }
    }
  }

  std::string str() && { return std::move(out_); }

 private:
  void line(std::size_t indent, std::string_view text) {
    out_.append(indent, ' ');
    out_ += text;
    out_ += '\n';
  }

  void member(std::string_view key, const Checked& value, const FieldSpec& field, std::size_t indent) {
    if (field.type == FieldType::either) {
      // The alternative of the value's shape (a list, a mapping or a scalar), as the walker picks it.
      const FieldType shape = value.type == Checked::Type::list    ? FieldType::quantity_list
                              : value.type == Checked::Type::block ? FieldType::block
                                                                   : FieldType::quantity;
      const FieldSpec* alternative = alternative_for(field, shape);
      if (alternative == nullptr) throw std::logic_error("mission yaml: " + std::string(key) + " of no shape it takes");
      member(key, value, *alternative, indent);
      return;
    }
    const std::string head = std::string(key) + ":";
    if (is_scalar(value)) return line(indent, head + " " + scalar_text(value));
    const bool empty = value.type == Checked::Type::list ? value.items.empty() : value.members.empty();
    if (empty) {
      const bool of_many = value.type == Checked::Type::list || field.type == FieldType::block_map;
      if (of_many && !field.is_required) return;
      return line(indent, head + (value.type == Checked::Type::list ? " []" : " {}"));
    }
    if (value.type == Checked::Type::list) {
      if (field.type != FieldType::block_list) {
        // A list of numbers or words on one line, as the missions write their guesses.
        return line(indent, head + " " + flow_text(value));
      }
      line(indent, head);
      for (const Checked& item : value.items) list_item(item, *field.block, indent + 2);
      return;
    }
    line(indent, head);
    if (field.type == FieldType::block_map) {
      for (const auto& [name, entry] : value.members) {
        if (entry.members.empty()) {
          line(indent + 2, yaml_string(name) + ": {}");
        } else {
          line(indent + 2, yaml_string(name) + ":");
          block(entry, *field.block, indent + 4);
        }
      }
    } else if (field.type == FieldType::model) {
      block(value, *model_variant(field, value.member("model")->text), indent + 2);
    } else {
      block(value, *field.block, indent + 2);
    }
  }

  // "- " at `indent`, the item's first key after it and the rest aligned with that key.
  void list_item(const Checked& item, const BlockSpec& spec, std::size_t indent) {
    if (item.members.empty()) return line(indent, "- {}");
    YamlWriter inner;
    inner.block(item, spec, indent + 2);
    inner.out_.replace(0, indent + 2, std::string(indent, ' ') + "- ");
    out_ += inner.out_;
  }

  std::string out_;
  bool previous_had_several_lines_ = false;  // top level only
};

}  // namespace

std::string mission_yaml(const Checked& mission) {
  YamlWriter writer;
  writer.block(mission, mission_block(), 0);
  return std::move(writer).str();
}

std::string yaml_string(std::string_view text) { return plain_is_safe(text) ? std::string(text) : double_quoted(text); }

std::string yaml_number(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return fmt::format("{}", value);
}

}  // namespace loader

std::string resolved_mission_yaml(const MissionSettings& mission) {
  return "# mission-resolved.yaml, written by ascent solve: the mission as flown, in SI, every default filled in, "
         "every --set and solved value applied; solving it flies the same trajectory without iterating.\n" +
         loader::mission_yaml(resolved_tree(mission));
}

}  // namespace ascent

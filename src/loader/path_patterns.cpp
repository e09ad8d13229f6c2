#include "loader/path_patterns.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "loader/field_table.h"

namespace ascent::loader {

namespace {

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

// What stands for an item of a list: its id's placeholder where items are named by one (a stage
// of motion is `burn1`, so STAGE_ID; list_item_path() drops the list's key for those), else N.
std::string item_pattern(const std::string& list_path, const FieldSpec& list) {
  if (list.block->named_by.empty()) return join(list_path, "N");
  std::string placeholder(list.block->name);
  std::transform(placeholder.begin(), placeholder.end(), placeholder.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  placeholder += "_ID";
  const auto dot = list_path.rfind('.');
  return dot == std::string::npos ? placeholder : join(list_path.substr(0, dot), placeholder);
}

PathPattern pattern_of(std::string text, const FieldSpec& number, bool three_d) {
  PathPattern p;
  p.pattern = std::move(text);
  p.integer = number.type == FieldType::integer;
  p.kind = number.unit;
  p.kind_varies = number.kind_from != KindFrom::fixed;
  p.three_d = three_d || number.three_d;
  p.description = number.description;
  return p;
}

// The walk of number_paths.cpp's collect(), over the table alone: every list has "an" item.
void collect(const BlockSpec& spec, const std::string& path, bool three_d, std::vector<PathPattern>& out) {
  for (const FieldSpec& field : spec.fields) {
    if (field.number.get != nullptr) {
      out.push_back(pattern_of(join(path, field.key), field, three_d));
      continue;
    }
    if (field.settings.count == nullptr || field.block == nullptr) continue;
    const bool inner_3d = three_d || field.three_d;
    if (field.type == FieldType::node_table) {
      out.push_back(pattern_of(join(join(path, field.key), "N"), field.block->fields[1], inner_3d));
      out.back().description = field.description;  // the table's: the node's angle has no words of its own
      continue;
    }
    const std::string inner = field.type == FieldType::block_list ? item_pattern(join(path, field.key), field)
                                                                  : join(path, field.key);
    collect(*field.block, inner, inner_3d, out);
  }
}

// Up to the first ". " that ends a sentence: not the one of "Eq. (5)", "e.g. " or "i.e. ".
std::string first_sentence(std::string_view text) {
  std::size_t end = text.find(". ");
  const auto abbreviation = [&](std::size_t at) {
    for (std::string_view a : {"Eq", "Eqs", "e.g", "i.e", "cf"}) {
      if (at >= a.size() && text.substr(at - a.size(), a.size()) == a) return true;
    }
    return false;
  };
  while (end != std::string_view::npos && abbreviation(end)) end = text.find(". ", end + 2);
  std::string s(end == std::string_view::npos ? text : text.substr(0, end + 1));
  std::replace(s.begin(), s.end(), '|', '/');  // a Markdown table's cell
  return s;
}

std::string measures(const PathPattern& p) {
  if (p.integer) return "an integer";
  if (p.kind_varies) return "the kind of the value it goes with";
  return std::string(units::info(p.kind).noun);
}

}  // namespace

std::vector<PathPattern> number_path_patterns() {
  std::vector<PathPattern> all;
  collect(mission_block(), "", false, all);
  std::vector<PathPattern> out;
  for (PathPattern& p : all) {
    const bool seen = std::any_of(out.begin(), out.end(), [&](const PathPattern& q) { return q.pattern == p.pattern; });
    if (!seen) out.push_back(std::move(p));
  }
  return out;
}

std::string number_path_patterns_markdown() {
  std::string out = "| path | a value of | what it is |\n|---|---|---|\n";
  for (const PathPattern& p : number_path_patterns()) {
    out += fmt::format("| `{}` | {}{} | {} |\n", p.pattern, measures(p), p.three_d ? " (3-D model)" : "",
                       first_sentence(p.description));
  }
  return out;
}

}  // namespace ascent::loader

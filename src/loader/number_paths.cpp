#include "loader/number_paths.h"

#include <stdexcept>

namespace ascent::loader {

namespace {

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

// The settings struct a route leads to, from the mission's.
const void* block_at(const MissionSettings& mission, const std::vector<NumberPath::Step>& route) {
  void* block = const_cast<MissionSettings*>(&mission);  // item() reads only; write() owns a mutable one
  for (const auto& step : route) {
    if (step.item >= step.block->settings.count(block)) throw std::logic_error("number path: an item the mission lacks");
    block = step.block->settings.item(block, step.item);
  }
  return block;
}

void collect(const BlockSpec& spec, void* block, const std::string& path, std::vector<NumberPath::Step>& route,
             std::vector<NumberPath>& out) {
  for (const FieldSpec& field : spec.fields) {
    if (field.number.get != nullptr) {
      if (field.number.present(block)) out.push_back({join(path, field.key), route, &field});
      continue;
    }
    if (field.settings.count == nullptr) continue;
    const std::size_t n = field.settings.count(block);
    if (field.type == FieldType::node_table) {
      // Node N's path is the table's and N: it names the node's angle (its time is no path).
      for (std::size_t i = 0; i < n; ++i) {
        route.push_back({&field, i});
        out.push_back({list_item_path(join(path, field.key), nullptr, i), route, &field.block->fields[1]});
        route.pop_back();
      }
      continue;
    }
    for (std::size_t i = 0; i < n; ++i) {
      void* item = field.settings.item(block, i);
      std::string item_path = join(path, field.key);
      if (field.type == FieldType::block_list) {
        item_path = list_item_path(item_path, field.settings.id ? &field.settings.id(item) : nullptr, i);
      }
      route.push_back({&field, i});
      collect(*field.block, item, item_path, route, out);
      route.pop_back();
    }
  }
}

}  // namespace

double NumberPath::read(const MissionSettings& mission) const { return field->number.get(block_at(mission, route)); }

void NumberPath::write(MissionSettings& mission, double value) const {
  field->number.set(const_cast<void*>(block_at(mission, route)), value);
}

bool NumberPath::in_stage() const { return !route.empty() && route.front().block->key == "stages"; }
bool NumberPath::in_vehicle() const { return !route.empty() && route.front().block->key == "vehicle"; }
std::size_t NumberPath::stage_index() const { return route.front().item; }

std::string_view NumberPath::suffix() const {
  const std::string_view all = text;
  const auto dot = all.find('.');
  return dot == std::string_view::npos ? all : all.substr(dot + 1);
}

std::string list_item_path(const std::string& list_path, const std::string* id, std::size_t index) {
  if (id == nullptr) return join(list_path, std::to_string(index + 1));
  const auto dot = list_path.rfind('.');
  return dot == std::string::npos ? *id : join(list_path.substr(0, dot), *id);
}

std::vector<NumberPath> number_paths(const MissionSettings& mission) {
  std::vector<NumberPath> out;
  std::vector<NumberPath::Step> route;
  collect(mission_block(), const_cast<MissionSettings*>(&mission), "", route, out);
  return out;
}

std::optional<NumberPath> find_number_path(const MissionSettings& mission, std::string_view text) {
  for (NumberPath& p : number_paths(mission)) {
    if (p.text == text) return std::move(p);
  }
  return std::nullopt;
}

}  // namespace ascent::loader

#include "loader/overrides.h"

#include <algorithm>

#include <yaml-cpp/node/impl.h>

#include "base/input_error.h"
#include "loader/suggest.h"
#include "loader/yaml_scalar.h"

namespace ascent {

Override parse_override(std::string_view text) {
  const auto equals = text.find('=');
  const std::string expected = "PATH=VALUE, such as burn1.duration=\"130 s\"";
  if (equals == std::string_view::npos) {
    throw InputError(InputError::Kind::shape, "--set", 0, 0, "", loader::quote_for_message(text) + " (no \"=\")",
                     expected);
  }
  if (equals == 0) {
    throw InputError(InputError::Kind::shape, "--set", 0, 0, "",
                     loader::quote_for_message(text) + " (no path before \"=\")", expected);
  }
  return Override{std::string(text.substr(0, equals)), std::string(text.substr(equals + 1))};
}

}  // namespace ascent

namespace ascent::loader {

Overrides::Overrides(const std::vector<Override>& overrides) {
  for (const auto& o : overrides) {
    Entry entry;
    entry.path = o.path;
    entry.source = std::make_unique<Source>(Source::override_value(o.path, o.value));
    const auto documents = parse_documents(*entry.source, o.path);
    if (documents.size() > 1) {
      throw InputError(InputError::Kind::syntax, "--set", 0, 0, o.path, "several YAML documents", "one value");
    }
    // An empty VALUE is no value, as an empty plain scalar is in a file.
    entry.node = documents.empty() ? YAML::Node(YAML::NodeType::Null) : documents.front();
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.path == o.path; }),
                   entries_.end());
    entries_.push_back(std::move(entry));
  }
}

std::optional<Overrides::Value> Overrides::take(const std::string& path) {
  for (auto& e : entries_) {
    if (e.path == path) {
      e.taken = true;
      return Value{e.node, e.source.get()};
    }
  }
  return std::nullopt;
}

std::optional<std::string> Overrides::first_below(const std::string& path) const {
  const std::string prefix = path + ".";
  for (const auto& e : entries_) {
    if (e.path.compare(0, prefix.size(), prefix) == 0) return e.path;
  }
  return std::nullopt;
}

bool Overrides::took(const std::string& path) const {
  return std::any_of(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.taken && e.path == path; });
}

void Overrides::check_all_taken() const {
  for (const auto& e : entries_) {
    if (e.taken) continue;
    std::string expected =
        "a path to a value of this mission: STAGE_ID.FIELD, STAGE_ID.tilt.FIELD, STAGE_ID.attitude.pitch.N, "
        "STAGE_ID.attitude.heading.N, environment.FIELD, integrator.FIELD, launch_site.FIELD, "
        "targets.N.FIELD (N from 1), vehicle.payload, vehicle.STAGE_ID.FIELD, capability.FIELD, "
        "name or description";
    if (const auto guess = nearest(e.path, known_paths_)) expected += " (did you mean " + *guess + "?)";
    // The path goes into `found`, quoted: it is the user's text, not a path of the mission.
    throw InputError(InputError::Kind::shape, "--set", 0, 0, "",
                     "the path " + quote_for_message(e.path) + ", which this mission does not have", expected);
  }
}

}  // namespace ascent::loader

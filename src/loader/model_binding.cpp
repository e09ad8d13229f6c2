#include "loader/model_binding.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <fmt/format.h>

#include "base/input_error.h"
#include "loader/value_checks.h"
#include "loader/yaml_scalar.h"
#include "physics/csv_table.h"
#include "physics/table_aerodynamics.h"
#include "physics/table_atmosphere.h"

namespace ascent::loader {

namespace {

using units::Kind;

void require_positive(const BlockReader& r, std::string_view key, double value, std::string_view what) {
  if (value > 0.0) return;
  fail_semantic(r.place_of(key), r.path_of(key), r.member(key) ? r.member(key)->written : fmt::format("{}", value),
                std::string(what) + " greater than 0");
}

// The table file named at r's `file`, relative to the mission file's directory, made absolute (so
// that the resolved mission names it wherever it is read from).
std::string table_path(const BlockReader& r, const std::string& mission_file) {
  const std::filesystem::path written(r.text("file"));
  std::filesystem::path dir;
  if (mission_file != "-" && mission_file != "<stdin>") dir = std::filesystem::path(mission_file).parent_path();
  const std::filesystem::path joined = written.is_absolute() ? written : dir / written;
  std::error_code ignored;
  const std::filesystem::path absolute = std::filesystem::absolute(joined, ignored);
  return (absolute.empty() ? joined : absolute).lexically_normal().string();
}

// Reads and parses a table file; problems become InputErrors (see bind_models).
template <class Table, class Parse>
std::shared_ptr<const Table> read_table(const BlockReader& r, const std::string& path, const Parse& parse,
                                        std::string_view columns) {
  // A directory opens as a stream on Linux and reads as empty: say what it is instead.
  std::error_code error;
  const bool directory = std::filesystem::is_directory(path, error);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in && !directory) text << in.rdbuf();
  if (directory || !in || in.bad()) {
    fail_semantic(r.place_of("file"), r.path_of("file"),
                  r.member("file")->written + " (" + quote_for_message(path) +
                      (directory ? " is a directory)" : " cannot be read)"),
                  "a readable CSV file, relative to the mission file");
  }
  try {
    return std::make_shared<const Table>(parse(text.str()));
  } catch (const TableParseError& e) {
    // At the table's own line: that is where the problem is to be fixed.
    throw InputError(InputError::Kind::semantic, path, e.line(), e.line() > 0 ? 1 : 0, r.path_of("file"), e.message(),
                     fmt::format("a table with the columns {}", columns));
  } catch (const std::invalid_argument& e) {
    throw InputError(InputError::Kind::semantic, path, 0, 0, r.path_of("file"), e.what(),
                     fmt::format("a table with the columns {}", columns));
  }
}

}  // namespace

void bind_models(const BlockReader& env, const std::string& mission_file, EnvironmentSettings& e) {
  e.atmosphere = value_named(atmosphere_choices(), env.model_name("atmosphere"));
  if (e.atmosphere == AtmosphereModel::exponential) {
    const BlockReader m = env.model_block("atmosphere");
    e.exponential_atmosphere = {m.number("density"), m.number("scale_height")};
    require_positive(m, "density", e.exponential_atmosphere.density_kg_m3, "a density");
    require_positive(m, "scale_height", e.exponential_atmosphere.scale_height_m, "a length");
  } else if (e.atmosphere == AtmosphereModel::table) {
    const BlockReader m = env.model_block("atmosphere");
    e.atmosphere_table_file = table_path(m, mission_file);
    e.atmosphere_table = read_table<AtmosphereTableSettings>(m, e.atmosphere_table_file, parse_atmosphere_table,
                                                             "altitude_km, pressure_pa, density_kg_m3");
  }

  e.aerodynamics = value_named(aerodynamics_choices(), env.model_name("aerodynamics"));
  if (e.aerodynamics == AerodynamicsModel::constant) {
    const BlockReader m = env.model_block("aerodynamics");
    e.constant_aerodynamics = {m.number("drag_coefficient"), m.number("lift_slope")};
    if (!(e.constant_aerodynamics.drag_coefficient >= 0.0)) {
      fail_semantic(m.place_of("drag_coefficient"), m.path_of("drag_coefficient"),
                    m.member("drag_coefficient")->written, "a drag coefficient of 0 or more");
    }
  } else if (e.aerodynamics == AerodynamicsModel::table) {
    const BlockReader m = env.model_block("aerodynamics");
    e.aerodynamics_table_file = table_path(m, mission_file);
    e.aerodynamics_table = read_table<AerodynamicsTableSettings>(m, e.aerodynamics_table_file, parse_aerodynamics_table,
                                                                 "mach, cd0, cdl, lift_slope");
  }
}

IntegratorSettings bind_integrator(const BlockReader& r) {
  IntegratorSettings s;
  s.method = value_named(integrator_choices(), r.text("method"));
  s.split_at_events = r.boolean("split_at_events");
  const BlockSpec& spec = *mission_block().field("integrator")->block;
  bind_numbers(r, spec, &s);
  require_bounds(r, spec, &s);
  if (const Checked* step = r.member("output_step")) {
    if (s.method != IntegratorMethod::dopri5) {
      fail_semantic(*step, step->written + " with method " + r.text("method"),
                    "output_step only with method: dopri5 (rk4 writes a row at every step of its mesh)");
    }
  }
  return s;
}

LaunchSettings bind_launch(const BlockReader& launch) {
  LaunchSettings s;
  if (!launch.member("pitch_over")) return s;
  const BlockReader r = launch.block("pitch_over");
  const BlockSpec& spec = *mission_block().field("launch")->block->field("pitch_over")->block;
  PitchOverSettings& p = s.pitch_over.emplace();
  bind_numbers(r, spec, &p);  // exactly one of altitude and time, by the shape
  require_bounds(r, spec, &p);
  return s;
}

}  // namespace ascent::loader

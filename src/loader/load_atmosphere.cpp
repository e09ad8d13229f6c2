// load_atmosphere_text(): one environment.atmosphere value on its own, for `ascent atmosphere`.
// It goes through the same table, walker and binding as a mission's, so a model means the same
// thing (and is refused with the same messages) on the command line as in a file.
#include <yaml-cpp/node/convert.h>
#include <yaml-cpp/node/detail/impl.h>
#include <yaml-cpp/node/impl.h>

#include "base/input_error.h"
#include "loader/block_reader.h"
#include "loader/field_table.h"
#include "loader/load_mission.h"
#include "loader/model_binding.h"
#include "loader/source.h"
#include "loader/walk.h"

namespace ascent {

EnvironmentSettings load_atmosphere_text(std::string_view text, const std::string& source_name) {
  using namespace loader;
  const BlockSpec& environment = *mission_block().field("environment")->block;
  const FieldSpec& field = *environment.field("atmosphere");
  const Source source = Source::file(source_name, text);
  const std::vector<YAML::Node> documents = parse_documents(source, std::string(field.key));
  if (documents.size() != 1) {
    throw InputError(InputError::Kind::shape, source_name, 0, 0, std::string(field.key),
                     documents.empty() ? "nothing" : "several YAML documents", expected_text(field));
  }
  YAML::Node block(YAML::NodeType::Map);
  block[std::string(field.key)] = documents.front();
  const Checked checked = walk_block(block, source, environment);
  EnvironmentSettings settings;
  bind_models(BlockReader(checked, environment), "-", settings);
  return settings;
}

}  // namespace ascent

// Text escaped for XML 1.0, for the XML ascent writes (the KML of `ascent export`, the JUnit
// report of `ascent check --junit`): beside json_writer.h, as both outputs and reports use it.
#pragma once

#include <string>
#include <string_view>

namespace ascent {

// `text` escaped for XML character data, or (in_attribute) for a double-quoted attribute, where
// line breaks and tabs are kept as character references. Characters XML 1.0 cannot hold
// (controls other than tab and the line breaks) become U+FFFD.
std::string xml_escaped(std::string_view text, bool in_attribute);

}  // namespace ascent

#include "base/xml_text.h"

namespace ascent {

std::string xml_escaped(std::string_view text, bool in_attribute) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += in_attribute ? "&quot;" : "\""; break;
      case '\n': out += in_attribute ? "&#10;" : "\n"; break;
      case '\r': out += in_attribute ? "&#13;" : "\r"; break;
      case '\t': out += in_attribute ? "&#9;" : "\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += "\xEF\xBF\xBD";  // U+FFFD: XML 1.0 has no way to write the character itself
        } else {
          out += c;
        }
    }
  }
  return out;
}

}  // namespace ascent

#include "loader/source.h"

#include <algorithm>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/node/parse.h>
#include <yaml-cpp/parser.h>

#include "base/input_error.h"

namespace ascent::loader {

namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

struct TextProblem {
  std::size_t pos = 0;
  std::string found;
  std::string expected;
};

// YAML 1.2 streams are Unicode, and yaml-cpp passes undecodable bytes through unchecked, so the
// loader checks them itself: well-formed UTF-8 (no overlong forms, no surrogates) of printable
// characters (c-printable: tab, line feed, carriage return, and everything from U+0020 except
// DEL, the C1 controls other than NEL, U+FFFE and U+FFFF).
std::optional<TextProblem> find_text_problem(std::string_view text) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  std::size_t i = 0;
  while (i < text.size()) {
    const unsigned char lead = byte(i);
    std::size_t length = 1;
    char32_t code = lead;
    if (lead >= 0x80) {
      char32_t minimum = 0;
      if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2, code = lead & 0x1F, minimum = 0x80;
      } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3, code = lead & 0x0F, minimum = 0x800;
      } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4, code = lead & 0x07, minimum = 0x10000;
      } else {
        length = 0;
      }
      for (std::size_t k = 1; length != 0 && k < length; ++k) {
        if (i + k >= text.size() || (byte(i + k) & 0xC0) != 0x80) {
          length = 0;
        } else {
          code = (code << 6) | (byte(i + k) & 0x3F);
        }
      }
      if (length == 0 || code < minimum || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) {
        return TextProblem{i, fmt::format("the byte 0x{:02X}, which is not UTF-8", lead), "UTF-8 text"};
      }
    }
    const bool printable = code == '\t' || code == '\n' || code == '\r' || (code >= 0x20 && code < 0x7F) ||
                           code == 0x85 || (code >= 0xA0 && code != 0xFFFE && code != 0xFFFF);
    if (!printable) {
      return TextProblem{i, fmt::format("the control character U+{:04X}", static_cast<unsigned>(code)),
                         "printable text (YAML allows no control characters but tab and line breaks)"};
    }
    i += length;
  }
  return std::nullopt;
}

bool is_continuation_byte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// yaml-cpp 0.7's LoadAll never returns on a token that cannot start a node where a document
// begins, such as a ',' outside a flow collection (a file holding just ",", or a stray comma
// after a block): each round makes an empty document at the token without consuming it, and
// pushes it, until memory runs out (yaml-cpp issue #1040, fixed upstream after 0.8 by PR #1319).
// This event handler walks the documents first, without building nodes: a document that is one
// null at the same place as the previous one is that loop.
class StuckParserGuard : public YAML::EventHandler {
 public:
  // The place of the token the parser is stuck on, if it is.
  std::optional<YAML::Mark> stuck_at(std::string_view text) {
    std::istringstream in{std::string(text)};
    YAML::Parser parser(in);
    std::optional<YAML::Mark> previous_null;
    while (true) {
      events_ = 0;
      lone_null_.reset();
      if (!parser.HandleNextDocument(*this)) return std::nullopt;
      const std::optional<YAML::Mark> null_document = events_ == 1 ? lone_null_ : std::nullopt;
      if (null_document && previous_null && null_document->pos == previous_null->pos) return null_document;
      previous_null = null_document;
    }
  }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override {
    ++events_;
    lone_null_ = mark;
  }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { ++events_; }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override { ++events_; }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    ++events_;
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    ++events_;
  }
  void OnMapEnd() override {}

 private:
  int events_ = 0;
  std::optional<YAML::Mark> lone_null_;
};

}  // namespace

Source::Source(std::string name, std::string text, bool positioned, std::string_view path)
    : name_(std::move(name)), text_(std::move(text)), positioned_(positioned) {
  line_starts_.push_back(0);
  block_counts_.reserve(text_.size() / kPlaceBlock + 1);
  std::size_t code_points = 0;
  for (std::size_t i = 0; i < text_.size(); ++i) {
    if (i % kPlaceBlock == 0) block_counts_.push_back(code_points);
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
    if (!is_continuation_byte(text_[i])) ++code_points;
  }
  if (text_.size() % kPlaceBlock == 0) block_counts_.push_back(code_points);
  if (const auto problem = find_text_problem(text_)) {
    const Place where = place(static_cast<long>(problem->pos));
    throw InputError(InputError::Kind::syntax, where.file, where.line, where.column, std::string(path),
                     problem->found, problem->expected);
  }
}

Source Source::file(std::string name, std::string_view text) {
  if (text.substr(0, kByteOrderMark.size()) == kByteOrderMark) text.remove_prefix(kByteOrderMark.size());
  return Source(std::move(name), std::string(text), true, "");
}

Source Source::override_value(std::string_view path, std::string_view value) {
  return Source("--set", std::string(value), false, path);
}

Place Source::place(long pos) const {
  if (!positioned_ || pos < 0) return whole();
  const auto offset = std::min(static_cast<std::size_t>(pos), text_.size());
  const auto next_line = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const std::size_t start = *(next_line - 1);
  const std::size_t column = code_points_before(offset) - code_points_before(start);
  return Place{name_, static_cast<int>(next_line - line_starts_.begin()), static_cast<int>(column) + 1};
}

std::size_t Source::code_points_before(std::size_t offset) const {
  const std::size_t block = offset / kPlaceBlock;
  const auto from = text_.begin() + static_cast<long>(block * kPlaceBlock);
  const auto to = text_.begin() + static_cast<long>(offset);
  place_bytes_scanned_ += offset - block * kPlaceBlock;
  return block_counts_[block] + static_cast<std::size_t>(std::count_if(from, to, [](char c) { return !is_continuation_byte(c); }));
}

std::vector<YAML::Node> parse_documents(const Source& source, const std::string& path) {
  const std::string expected = source.positioned() ? "a YAML 1.2 document"
                                                   : "a YAML value, such as 130 s or {amplitude: -0.001, start: 10 s, duration: 25 s}";
  const auto fail = [&](const YAML::Mark& mark, std::string found, const std::string& wanted) {
    const Place where = source.place(mark);
    return InputError(InputError::Kind::syntax, where.file, where.line, where.column, path, std::move(found), wanted);
  };
  const auto token_at = [&](const YAML::Mark& mark) {
    const std::string& text = source.text();
    return text.empty() || mark.pos < 0 ? '\0' : text[std::min(static_cast<std::size_t>(mark.pos), text.size() - 1)];
  };
  const std::string stray_comma = "invalid YAML (a ',' outside a flow list or mapping)";
  try {
    if (const std::optional<YAML::Mark> stuck = StuckParserGuard().stuck_at(source.text())) {
      const char token = token_at(*stuck);
      throw fail(*stuck, token == ',' ? stray_comma : fmt::format("invalid YAML (an unexpected '{}')", token), expected);
    }
    return YAML::LoadAll(source.text());
  } catch (const YAML::DeepRecursion& e) {
    // Its own message is only "bad file": say what happened.
    throw fail(e.mark, fmt::format("collections nested {} levels deep, where the YAML parser stops", e.depth()),
               "a mission nested a few levels deep");
  } catch (const YAML::ParserException& e) {
    // A comma in block context makes yaml-cpp say what it missed ("end of map not found"), not
    // what it found: name the comma.
    throw fail(e.mark, token_at(e.mark) == ',' ? stray_comma : "invalid YAML (" + e.msg + ")", expected);
  } catch (const YAML::Exception& e) {
    throw fail(e.mark, "invalid YAML (" + e.msg + ")", expected);
  }
}

}  // namespace ascent::loader

// A text the loader reads YAML from (a mission file or one `--set` value), and how places in it
// are named in messages.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/node/node.h>

namespace ascent::loader {

// Where a value was written. line 0: not tied to a place (a --set value, a missing file).
struct Place {
  std::string file;
  int line = 0;    // 1-based
  int column = 0;  // 1-based, in characters (code points), as editors count them
};

class Source {
 public:
  // A mission file's text, its name as messages show it. A leading UTF-8 byte-order mark is
  // dropped. Throws InputError (syntax) when the text is not printable UTF-8, as YAML requires.
  static Source file(std::string name, std::string_view text);

  // One --set VALUE: checked like a file, but places inside it mean nothing to the user, so they
  // are reported as the override itself (file "--set", no line). `path` names it in messages.
  static Source override_value(std::string_view path, std::string_view value);

  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }
  bool positioned() const { return positioned_; }

  // The place of byte offset `pos` (yaml-cpp's Mark::pos); the whole source when pos < 0.
  Place place(long pos) const;
  Place place(const YAML::Mark& mark) const { return place(static_cast<long>(mark.pos)); }
  Place whole() const { return Place{name_, 0, 0}; }

 private:
  Source(std::string name, std::string text, bool positioned, std::string_view path);

  std::string name_;
  std::string text_;
  bool positioned_ = true;
  // Code points before `offset`: the count at the block boundary below it plus a scan of at most
  // kPlaceBlock bytes, so place() costs O(log lines + kPlaceBlock) whatever the line's length
  // (counting from the line's start was quadratic in a long flow list's length).
  std::size_t code_points_before(std::size_t offset) const;

 public:
  static constexpr std::size_t kPlaceBlock = 64;
  // Bytes place() has scanned so far: the deterministic measure of its cost that the regression
  // test loader.place_is_linear_on_long_lines reads (a clock would vary with the machine's load).
  std::size_t place_bytes_scanned() const { return place_bytes_scanned_; }

 private:
  std::vector<std::size_t> line_starts_;   // byte offset of each line's first character
  std::vector<std::size_t> block_counts_;  // code points before byte k * kPlaceBlock, k = 0, 1, ...
  mutable std::size_t place_bytes_scanned_ = 0;
};

// The YAML documents of the source, in order. Every yaml-cpp exception becomes an InputError of
// kind syntax at the place yaml-cpp reports (nesting too deep is named as such); `path` is the
// path the error names (empty for a whole file, the override's path for a --set value).
std::vector<YAML::Node> parse_documents(const Source& source, const std::string& path);

}  // namespace ascent::loader

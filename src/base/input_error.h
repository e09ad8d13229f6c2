// The one error type for bad input, wherever it is found: the loader's mission and table files,
// the command line's --set and quantity options, a sweep's vary specs. Every such error ends the
// program with exit status 2, so it lives below every layer that can raise or report it.
#pragma once

#include <stdexcept>
#include <string>

namespace ascent {

// Bad input: names the file, line and column, the path of the value, what was found and what
// was expected.
class InputError : public std::runtime_error {
 public:
  enum class Kind { unreadable, syntax, shape, semantic };
  InputError(Kind kind, std::string file, int line, int column, std::string path, std::string found,
             std::string expected);
  Kind kind() const { return kind_; }
  const std::string& file() const { return file_; }
  int line() const { return line_; }      // 1-based; 0 when not tied to a place in the file
  int column() const { return column_; }  // 1-based
  const std::string& path() const { return path_; }
  const std::string& found() const { return found_; }
  const std::string& expected() const { return expected_; }

 private:
  Kind kind_;
  std::string file_;
  int line_;
  int column_;
  std::string path_;
  std::string found_;
  std::string expected_;
};

}  // namespace ascent

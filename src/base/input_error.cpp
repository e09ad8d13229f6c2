// InputError's one-line message, the format every invalid input is reported in:
//   FILE:LINE:COL: PATH: found FOUND, expected EXPECTED
// LINE:COL is left out when the error is not tied to a place (a missing file, a --set value),
// PATH when it concerns the whole file (a YAML syntax error, an empty file).
#include "base/input_error.h"

#include <utility>

#include <fmt/format.h>

namespace ascent {

namespace {

std::string compose(const std::string& file, int line, int column, const std::string& path, const std::string& found,
                    const std::string& expected) {
  std::string out = file;
  if (line > 0) out += fmt::format(":{}:{}", line, column);
  out += ": ";
  if (!path.empty()) out += path + ": ";
  out += "found " + found + ", expected " + expected;
  return out;
}

}  // namespace

InputError::InputError(Kind kind, std::string file, int line, int column, std::string path, std::string found,
                       std::string expected)
    : std::runtime_error(compose(file, line, column, path, found, expected)),
      kind_(kind),
      file_(std::move(file)),
      line_(line),
      column_(column),
      path_(std::move(path)),
      found_(std::move(found)),
      expected_(std::move(expected)) {}

}  // namespace ascent

#include "report/csv_records.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "base/input_error.h"

namespace ascent::report {
namespace {

InputError csv_error(const std::string& file, int line, int column, std::string found, std::string expected) {
  return InputError(InputError::Kind::syntax, file, line, column, "", std::move(found), std::move(expected));
}

// A record-by-record RFC 4180 scanner keeping the line and column of every position.
class Scanner {
 public:
  Scanner(std::string_view text, const std::string& file) : text_(text), file_(file) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // a byte-order mark from a spreadsheet
  }

  bool at_end() const { return pos_ >= text_.size(); }

  // The next record; call only when !at_end().
  CsvRecord next() {
    CsvRecord record;
    record.line = line_;
    while (true) {
      record.fields.push_back(field());
      if (at_end()) return record;
      const char c = text_[pos_];
      if (c == ',') {
        advance();
        continue;
      }
      // field() stops only at a comma, a line end or the end of the text.
      if (c == '\r') advance();
      advance();  // the LF
      return record;
    }
  }

 private:
  std::string field() {
    std::string out;
    if (!at_end() && text_[pos_] == '"') {
      const int line = line_, column = column_;
      advance();
      while (true) {
        if (at_end()) throw csv_error(file_, line, column, "a quoted field that never closes", "a closing quote");
        const char c = text_[pos_];
        advance();
        if (c != '"') {
          out.push_back(c);
          continue;
        }
        if (!at_end() && text_[pos_] == '"') {  // a doubled quote is one quote
          out.push_back('"');
          advance();
          continue;
        }
        break;
      }
      if (!at_end() && !is_separator(text_[pos_])) {
        throw csv_error(file_, line_, column_, fmt::format("'{}' after a closing quote", text_[pos_]),
                        "a comma or the end of the line");
      }
      return out;
    }
    while (!at_end() && !is_separator(text_[pos_])) {
      out.push_back(text_[pos_]);
      advance();
    }
    return out;
  }

  // A comma, LF, or the CR of a CRLF end the unquoted field.
  bool is_separator(char c) const {
    return c == ',' || c == '\n' || (c == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n');
  }

  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace

std::optional<std::size_t> CsvTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  return std::nullopt;
}

CsvTable parse_csv(std::string_view text, const std::string& file) {
  CsvTable table;
  table.file = file;
  Scanner scanner(text, file);
  if (scanner.at_end()) throw csv_error(file, 0, 0, "an empty file", "a CSV file with a header line");
  table.header = scanner.next().fields;
  for (std::size_t i = 0; i < table.header.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (table.header[i] == table.header[j]) {
        throw csv_error(file, 1, 1, fmt::format("the column '{}' twice (columns {} and {})", table.header[i], j + 1, i + 1),
                        "each column named once");
      }
    }
  }
  while (!scanner.at_end()) {
    CsvRecord record = scanner.next();
    // An empty line (a hand-edited file's last line, say) holds no record, though RFC 4180 has none.
    if (record.fields.size() == 1 && record.fields[0].empty() && table.header.size() > 1) continue;
    if (record.fields.size() != table.header.size()) {
      throw csv_error(file, record.line, 1,
                      fmt::format("{} field{}", record.fields.size(), record.fields.size() == 1 ? "" : "s"),
                      fmt::format("{}, one per header column", table.header.size()));
    }
    table.records.push_back(std::move(record));
  }
  return table;
}

CsvTable read_csv_file(const std::string& file) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(file, ec);
  if (status.type() == std::filesystem::file_type::not_found) {
    throw InputError(InputError::Kind::unreadable, file, 0, 0, "", "no such file", "a CSV file");
  }
  if (std::filesystem::is_directory(status)) {
    throw InputError(InputError::Kind::unreadable, file, 0, 0, "", "a folder", "a CSV file");
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) {
    throw InputError(InputError::Kind::unreadable, file, 0, 0, "", "a file that cannot be read", "a readable CSV file");
  }
  return parse_csv(text.str(), file);
}

std::optional<double> parse_number(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);  // from_chars takes no '+'
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace ascent::report

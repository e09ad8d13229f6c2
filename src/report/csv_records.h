// Reading back the CSV files ascent writes (a sweep's rows, trajectory.csv) for the commands that
// report on finished runs (`ascent stats`, `ascent export`). RFC 4180: fields separated by commas,
// a field with a comma, a quote or a line break quoted, its quotes doubled; records end in LF or
// CRLF; an empty line is skipped. The first record is the header. Fields are kept as text: what a column means is the
// reader's business (a sweep's `reason` is words, its value columns numbers or empty).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ascent::report {

struct CsvRecord {
  int line = 0;  // the physical line (from 1) the record starts on, as an editor shows it
  std::vector<std::string> fields;
};

struct CsvTable {
  std::string file;  // as the user named it, for messages
  std::vector<std::string> header;
  std::vector<CsvRecord> records;  // after the header, each as wide as the header

  // The header's index of `name`, if it has that column.
  std::optional<std::size_t> column(std::string_view name) const;
};

// Parses `text` read from `file`. Throws InputError (file, line and column) on an unterminated
// quote, text after a closing quote, an empty file, a repeated column name, or a record whose
// field count differs from the header's.
CsvTable parse_csv(std::string_view text, const std::string& file);

// Reads and parses `file`. Throws InputError when it cannot be read.
CsvTable read_csv_file(const std::string& file);

// `text` as a finite number (plain decimal or exponent form, read with std::from_chars, so in
// the C locale whatever the environment says); nullopt for anything else, the empty field too.
std::optional<double> parse_number(std::string_view text);

}  // namespace ascent::report

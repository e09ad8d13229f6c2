#include "report/sweep_statistics.h"

#include <optional>

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/json_writer.h"
#include "output/text_table.h"

namespace ascent::report {
namespace {

InputError table_error(const CsvTable& table, int line, int column, std::string found, std::string expected) {
  return InputError(InputError::Kind::semantic, table.file, line, column, "", std::move(found), std::move(expected));
}

// Whether column `c` holds only numbers and empty fields, and at least one number; else the
// first record whose field there is text.
struct ColumnKind {
  bool has_number = false;
  const CsvRecord* text = nullptr;
};

ColumnKind column_kind(const CsvTable& table, std::size_t c) {
  ColumnKind kind;
  for (const CsvRecord& record : table.records) {
    const std::string& field = record.fields[c];
    if (field.empty()) continue;
    if (!parse_number(field)) {
      kind.text = &record;
      return kind;
    }
    kind.has_number = true;
  }
  return kind;
}

// The 1-based column where field `c` of `record` starts is not kept by the parser; the field's
// index names it instead, as a spreadsheet's column number would.
int field_number(std::size_t c) { return static_cast<int>(c) + 1; }

}  // namespace

SweepStatistics sweep_statistics(const CsvTable& table, const std::vector<std::string>& columns) {
  const std::optional<std::size_t> status = table.column("status");
  if (!status) {
    throw table_error(table, 1, 1, "no 'status' column in the header",
                      "the CSV of an `ascent sweep` (case, the --vary paths, status, reason, ...)");
  }
  const std::optional<std::size_t> reason = table.column("reason");

  SweepStatistics statistics;
  statistics.rows = table.records.size();
  std::vector<const CsvRecord*> ok_rows;
  for (const CsvRecord& record : table.records) {
    const std::string& word = record.fields[*status];
    if (word == "ok") {
      ++statistics.ok;
      ok_rows.push_back(&record);
    } else if (word == "failed") {
      ++statistics.failed;
      ++statistics.reasons[reason ? record.fields[*reason] : std::string()];
    } else {
      throw table_error(table, record.line, field_number(*status), fmt::format("status '{}'", word), "ok or failed");
    }
  }

  std::vector<std::size_t> chosen;
  if (columns.empty()) {
    for (std::size_t c = 0; c < table.header.size(); ++c) {
      if (table.header[c] == "case") continue;
      const ColumnKind kind = column_kind(table, c);
      if (kind.has_number && !kind.text) chosen.push_back(c);
    }
  } else {
    for (const std::string& name : columns) {
      const std::optional<std::size_t> c = table.column(name);
      if (!c) {
        std::string header;
        for (const std::string& h : table.header) header += (header.empty() ? "" : ", ") + h;
        throw table_error(table, 1, 1, fmt::format("no column '{}'", name), fmt::format("one of {}", header));
      }
      const ColumnKind kind = column_kind(table, *c);
      if (kind.text) {
        throw table_error(table, kind.text->line, field_number(*c),
                          fmt::format("'{}' in column '{}'", kind.text->fields[*c], name), "a number or an empty field");
      }
      chosen.push_back(*c);
    }
  }

  for (std::size_t c : chosen) {
    std::vector<double> values;
    values.reserve(ok_rows.size());
    for (const CsvRecord* record : ok_rows) {
      if (const std::optional<double> x = parse_number(record->fields[c])) values.push_back(*x);
    }
    statistics.columns.emplace_back(table.header[c], sample_statistics(std::move(values)));
  }
  return statistics;
}

namespace {

void optional_value(JsonWriter& json, const char* key, const std::optional<double>& value) {
  json.key(key);
  if (value) {
    json.value(*value);
  } else {
    json.null();
  }
}

}  // namespace

std::string statistics_json(const SweepStatistics& statistics) {
  JsonWriter json;
  json.begin_object();
  json.key("rows").value(statistics.rows);
  json.key("ok").value(statistics.ok);
  json.key("failed").value(statistics.failed);
  json.key("reasons").begin_object();
  for (const auto& [reason, count] : statistics.reasons) json.key(reason).value(count);
  json.end_object();
  json.key("columns").begin_object();
  for (const auto& [name, s] : statistics.columns) {
    json.key(name).begin_object();
    json.key("n").value(s.n);
    optional_value(json, "mean", s.mean);
    optional_value(json, "sd", s.sd);
    optional_value(json, "min", s.min);
    optional_value(json, "p0.135", s.p00135);
    optional_value(json, "p50", s.p50);
    optional_value(json, "p99.865", s.p99865);
    optional_value(json, "max", s.max);
    optional_value(json, "p99.865_at_90", s.p99865_at_90);
    json.end_object();
  }
  json.end_object();
  json.end_object();
  return json.str();  // the writer ends a finished document with its newline
}

std::string statistics_text(const SweepStatistics& statistics) {
  std::string out = fmt::format("rows {}, ok {}, failed {}\n", statistics.rows, statistics.ok, statistics.failed);
  for (const auto& [reason, count] : statistics.reasons) {
    out += fmt::format("  {} failed: {}\n", count, reason.empty() ? "(no reason given)" : reason);
  }
  if (statistics.columns.empty()) return out;
  // 7 significant digits: a person reads the table; the JSON keeps every digit.
  const auto cell = [](const std::optional<double>& x) { return x ? fmt::format("{:.7g}", *x) : std::string("-"); };
  using Align = TextTable::Align;
  TextTable table({{"column", Align::left}, {"n"}, {"mean"}, {"sd"}, {"min"}, {"p0.135"}, {"p50"}, {"p99.865"},
                   {"max"}, {"p99.865_at_90"}});
  for (const auto& [name, s] : statistics.columns) {
    table.add_row({name, fmt::format("{}", s.n), cell(s.mean), cell(s.sd), cell(s.min), cell(s.p00135), cell(s.p50),
                   cell(s.p99865), cell(s.max), cell(s.p99865_at_90)});
  }
  out += "\n" + table.render();
  return out;
}

}  // namespace ascent::report

// `ascent stats`' report on a sweep's CSV (sweep/sweep_csv.h wrote it): the counts of ok and
// failed rows, the failures' reasons, and each numeric column's statistics over the ok rows
// (report/sample_statistics.h). Pure: a parsed table in, a report and its two renderings out.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "report/csv_records.h"
#include "report/sample_statistics.h"

namespace ascent::report {

struct SweepStatistics {
  std::size_t rows = 0, ok = 0, failed = 0;
  std::map<std::string, std::size_t> reasons;  // a failed row's reason: how many rows gave it
  std::vector<std::pair<std::string, SampleStatistics>> columns;  // in the order asked or of the file
};

// The statistics of `columns` (every numeric column when empty, in the file's order) over the
// rows whose `status` is ok. A numeric column is one whose fields are all numbers or empty
// (the sweep leaves undefined values empty), with at least one number, other than the case
// number (`case`, an index, not a result). An empty field is not a value: a column's n counts
// its numbers among the ok rows. Throws InputError (file, line, column) when the table has no
// `status` column, a row's status is neither ok nor failed, a named column is not in the
// header, or a named column holds text.
SweepStatistics sweep_statistics(const CsvTable& table, const std::vector<std::string>& columns);

// The contract's JSON object: {"rows", "ok", "failed", "reasons": {REASON: COUNT}, "columns":
// {NAME: {"n", "mean", "sd", "min", "p0.135", "p50", "p99.865", "max", "p99.865_at_90"}}};
// a statistic that is undefined is null. Ends in a newline.
std::string statistics_json(const SweepStatistics& statistics);

// The same as text: the counts, a line per reason, then a table with a row per column (numbers
// to 7 significant digits, "-" for an undefined one).
std::string statistics_text(const SweepStatistics& statistics);

}  // namespace ascent::report

#include "report/utc_time.h"

#include <fmt/format.h>

#include "base/input_error.h"

namespace ascent::report {

std::int64_t days_from_civil(std::int64_t year, unsigned month, unsigned day) {
  // Counted from March, so that the leap day is the last day of the (shifted) year.
  const std::int64_t y = month <= 2 ? year - 1 : year;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t year_of_era = y - era * 400;                                 // [0, 399]
  const unsigned shifted_month = month > 2 ? month - 3 : month + 9;              // March = 0
  const std::int64_t day_of_year = (153 * shifted_month + 2) / 5 + day - 1;      // [0, 365]
  const std::int64_t day_of_era = year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
  return era * 146097 + day_of_era - 719468;  // 719468: days from 0000-03-01 to 1970-01-01
}

CivilDate civil_from_days(std::int64_t days) {
  const std::int64_t z = days + 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t day_of_era = z - era * 146097;  // [0, 146096]
  const std::int64_t year_of_era = (day_of_era - day_of_era / 1460 + day_of_era / 36524 - day_of_era / 146096) / 365;
  const std::int64_t day_of_year = day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
  const std::int64_t shifted_month = (5 * day_of_year + 2) / 153;  // March = 0
  const unsigned day = static_cast<unsigned>(day_of_year - (153 * shifted_month + 2) / 5 + 1);
  const unsigned month = static_cast<unsigned>(shifted_month < 10 ? shifted_month + 3 : shifted_month - 9);
  return {year_of_era + era * 400 + (month <= 2 ? 1 : 0), month, day};
}

namespace {

bool leap(std::int64_t year) { return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0; }

unsigned days_in_month(std::int64_t year, unsigned month) {
  static constexpr unsigned kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && leap(year) ? 29 : kDays[month - 1];
}

}  // namespace

std::int64_t parse_utc(std::string_view text, const std::string& what) {
  const auto refuse = [&](const std::string& why) {
    return InputError(InputError::Kind::semantic, what, 0, 0, "", fmt::format("\"{}\"{}", text, why),
                      "a UTC time YYYY-MM-DDTHH:MM:SSZ, e.g. 2027-01-01T00:00:00Z");
  };
  // The pattern: digits at every position but the separators.
  static constexpr std::string_view kPattern = "dddd-dd-ddTdd:dd:ddZ";
  if (text.size() != kPattern.size()) throw refuse("");
  for (std::size_t i = 0; i < kPattern.size(); ++i) {
    const bool digit = text[i] >= '0' && text[i] <= '9';
    if (kPattern[i] == 'd' ? !digit : text[i] != kPattern[i]) throw refuse("");
  }
  const auto number = [&](std::size_t at, std::size_t width) {
    unsigned value = 0;
    for (std::size_t i = at; i < at + width; ++i) value = value * 10 + static_cast<unsigned>(text[i] - '0');
    return value;
  };
  const std::int64_t year = number(0, 4);
  const unsigned month = number(5, 2), day = number(8, 2), hour = number(11, 2), minute = number(14, 2),
                 second = number(17, 2);
  if (month < 1 || month > 12 || day < 1 || day > days_in_month(year, month)) throw refuse(" (no such date)");
  if (hour > 23 || minute > 59 || second > 59) throw refuse(" (no such time of day)");
  return days_from_civil(year, month, day) * 86400 + hour * 3600 + minute * 60 + second;
}

std::string format_utc(std::int64_t seconds) {
  const std::int64_t days = seconds >= 0 ? seconds / 86400 : (seconds - 86399) / 86400;
  const std::int64_t in_day = seconds - days * 86400;
  const CivilDate date = civil_from_days(days);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}Z", date.year, date.month, date.day, in_day / 3600,
                     in_day / 60 % 60, in_day % 60);
}

}  // namespace ascent::report

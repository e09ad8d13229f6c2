// UTC instants as CZML writes them (ISO 8601, "2027-01-01T00:00:00Z"): whole seconds since
// 1970-01-01T00:00:00Z on the proleptic Gregorian calendar, leap seconds not counted (as POSIX
// time and CZML's own intervals count them). Pure arithmetic, no time zone, no clock.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace ascent::report {

// "YYYY-MM-DDTHH:MM:SSZ" (years 0000 to 9999) to seconds since the Unix epoch. Throws
// InputError (naming `what`, the option it came from) for any other form or an impossible date.
std::int64_t parse_utc(std::string_view text, const std::string& what);

// The inverse: "YYYY-MM-DDTHH:MM:SSZ".
std::string format_utc(std::int64_t seconds);

// Days from 1970-01-01 to the date (negative before it), and back: the civil calendar counted in
// 400-year eras from 0000-03-01, each era 146097 days (H. Hinnant, "chrono-Compatible Low-Level
// Date Algorithms", days_from_civil and civil_from_days).
std::int64_t days_from_civil(std::int64_t year, unsigned month, unsigned day);
struct CivilDate {
  std::int64_t year;
  unsigned month, day;
};
CivilDate civil_from_days(std::int64_t days);

}  // namespace ascent::report

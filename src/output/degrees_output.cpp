#include "output/degrees_output.h"

#include <charconv>
#include <cmath>
#include <string>

#include <fmt/format.h>

namespace ascent {
namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

}  // namespace

double degrees_for_output(double radians) {
  const double degrees = radians * kDegreesPerRadian;
  if (!std::isfinite(degrees)) return degrees;
  const std::string text = fmt::format("{:.12g}", degrees);
  double rounded = degrees;
  std::from_chars(text.data(), text.data() + text.size(), rounded);  // locale-free
  return rounded;
}

}  // namespace ascent

// Angles at the output boundary: radians inside, degrees where a person reads them (summary.json,
// the CSVs, the text report).
#pragma once

namespace ascent {

// Degrees rounded to 12 significant digits: 90 deg read in and converted to radians comes back as
// 90, not 89.99999999999999 (the conversion itself is good to ~1e-14). NaN stays NaN.
double degrees_for_output(double radians);

}  // namespace ascent

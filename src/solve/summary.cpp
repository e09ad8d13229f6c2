#include "solve/summary.h"

namespace ascent {

std::string vary_text(const TargetResult& target) {
  std::string out;
  for (const std::string& path : target.vary_paths) out += (out.empty() ? "" : ", ") + path;
  return out;
}

}  // namespace ascent

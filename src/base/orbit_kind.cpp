#include "base/orbit_kind.h"

namespace ascent {

const char* orbit_kind_name(OrbitKind kind) {
  switch (kind) {
    case OrbitKind::closed: return "closed";
    case OrbitKind::suborbital: return "suborbital";
    case OrbitKind::escape: return "escape";
  }
  return "unknown";
}

}  // namespace ascent

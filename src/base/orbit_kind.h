// Which kind of two-body orbit a state enters. The orbit analysis decides it
// (analysis/orbit_elements.h); the injection record (base/injection_record.h) carries it up to
// the outputs and the checks, which print and compare its name.
#pragma once

namespace ascent {

enum class OrbitKind { closed, suborbital, escape };

const char* orbit_kind_name(OrbitKind kind);  // "closed", "suborbital", "escape"

}  // namespace ascent

// What a goal is measured on: the state at the end of a target's `at` stage and, for the inertial
// and orbit goals, the injection there (the flown inertial state in the 3-D model, Eq. (25)-(26)
// after the fact in the planar one). A plain record: the solve fills it, the field table's goal
// rows read it (loader/field_table.h, GoalSpec::of).
#pragma once

#include "base/injection_record.h"
#include "base/state_record.h"

namespace ascent {

struct GoalPoint {
  StateRecord state;
  Injection injection;  // NaN-filled unless a goal of the target reads it
};

}  // namespace ascent

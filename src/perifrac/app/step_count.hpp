#pragma once
// The number of steps of a dynamic run with time.end_time, checked: a count that is not
// finite, overflows, or is below one step (a density of 1e-300 gives a stable step of
// ~1e-155 s; a stable step above end_time gives none) is bad input, not a run that
// "completes" a negative or zero number of steps. time.steps (0 included) is not checked.
#include "perifrac/spec/case_spec.hpp"

namespace perifrac {

// Steps to reach time.end_time with the step dt; throws InputError naming time.end_time
// (or time.dt where the case gives it) with its line in the case file.
long steps_to_end_time(const CaseSpec& spec, double dt, double stable_dt);

// The most steps a run may have: 2^53, the largest count that step * dt and the time sum
// still resolve (and far below the overflow of a long).
inline constexpr double kMaxSteps = 9007199254740992.0;

}  // namespace perifrac

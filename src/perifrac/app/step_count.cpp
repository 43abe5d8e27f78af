// The checked step count of a dynamic run (step_count.hpp).
#include "perifrac/app/step_count.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "perifrac/core/error.hpp"

namespace perifrac {

namespace {

[[noreturn]] void refuse(const CaseSpec& spec, const SourceRef& where, const std::string& key,
                         const std::string& what) {
  // No line: the value came from --set (CaseContext::ref).
  throw InputError(where.line > 0 ? spec.file : "--set", where.line, where.column, key, what);
}

}  // namespace

long steps_to_end_time(const CaseSpec& spec, double dt, double stable_dt) {
  const double end_time = *spec.time.end_time;
  const bool given_dt = spec.time.dt.has_value();
  // The key to blame: time.dt where the case sets it, else end_time (the step is derived).
  const SourceRef& where = given_dt ? spec.time.dt_source : spec.time.end_time_source;
  const std::string key = given_dt ? "time.dt" : "time.end_time";
  const std::string origin =
      given_dt ? fmt::format("dt = {:.6g} s", dt)
               : fmt::format("dt = {:.6g} s, {} x the estimated stable step {:.6g} s", dt,
                             spec.time.safety_factor, stable_dt);
  if (!std::isfinite(dt) || !(dt > 0))
    refuse(spec, where, key,
           fmt::format("the time step is not a positive finite number ({}): no deformable body "
                       "or fluid sets it; give time.dt, or time.steps", origin));
  const double ratio = end_time / dt;
  if (!std::isfinite(ratio) || ratio > kMaxSteps)
    refuse(spec, where, key,
           fmt::format("end_time {:.6g} s needs {:.3g} steps of {} (at most {:.3g}): is a density "
                       "or a modulus off by orders of magnitude?", end_time, ratio, origin, kMaxSteps));
  // Within 1e-9 of a whole number of steps counts as that number (round-off of end/dt).
  const long steps = static_cast<long>(std::ceil(ratio - 1e-9));
  if (ratio < 1.0 - 1e-9 || steps < 1)
    refuse(spec, where, key,
           fmt::format("end_time {:.6g} s is shorter than one time step ({}): no step would end at "
                       "it; raise end_time, lower time.dt, or give time.steps: 0 to evaluate the "
                       "initial state only", end_time, origin));
  return steps;
}

}  // namespace perifrac

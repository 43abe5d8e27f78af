// The parameter table (parameter_table.hpp): time and output, and the region forms.
// Defaults live in spec/case_spec.hpp.
#include "perifrac/io/parameter_fields.hpp"

namespace perifrac::case_detail {

namespace {
using T = ParamType;
using B = ParamBounds::Kind;
}  // namespace

const Section<TimeSpec>& time_params() {
  using S = TimeSpec;
  static const Section<S> s{
      "time", "time",
      {
          {.key = "solver", .type = T::choice,
           .access = enum_choice<&S::solver>(),
           .bounds = {},
           .doc = "dynamic (velocity Verlet) or static (adaptive dynamic relaxation)",
           .choices = "dynamic|static", .choice_noun = "solver"},
          {.key = "steps", .type = T::integer, .access = {}, .bounds = {B::non_negative},
           .doc = "dynamic: exactly one of steps and end_time; 0 evaluates t = 0 only",
           .default_text = "one of steps, end_time"},
          {.key = "end_time", .type = T::number, .access = {}, .bounds = {B::positive},
           .doc = "dynamic: the time to stop at [s]", .default_text = "one of steps, end_time"},
          {.key = "dt", .type = T::number, .access = &S::dt, .bounds = {B::positive},
           .doc = "dynamic: the time step [s]", .default_text = "safety_factor × stable dt"},
          {.key = "safety_factor", .type = T::number, .access = &S::safety_factor,
           .bounds = {B::unit},
           .doc = "fraction of the stable time step; static: margin of the fictitious density"},
          {.key = "tolerance", .type = T::number, .access = &S::tolerance,
           .bounds = {B::open_unit}, .doc = "static only: stop at residual <= tolerance"},
          {.key = "max_iterations", .type = T::integer, .access = &S::max_iterations,
           .bounds = {B::at_least_one},
           .doc = "static only: else stop here, exit code 4"},
      }};
  return s;
}

const Section<InSituSpec>& in_situ_params() {
  using S = InSituSpec;
  static const Section<S> s{
      "in_situ", "in_situ",
      {
          {.key = "steps", .type = T::integer, .access = &S::steps, .bounds = {B::at_least_one},
           .doc = "steps of the in-situ phase: the loads ramp and settle, no bond breaks",
           .required = true},
          {.key = "damping", .type = T::number, .access = &S::damping, .bounds = {B::non_negative},
           .doc = "velocity-proportional damping during the phase only [1/s]",
           .default_text = "the case's damping"},
          {.key = "fracture_reference", .type = T::choice,
           .access = enum_choice<&S::fracture_reference>(), .bounds = {},
           .doc = "in_situ: s_c counts from each bond's tensile stretch at the phase's end; "
                  "undeformed: from the unstressed lattice (breaking only deferred)",
           .choices = "in_situ|undeformed", .choice_noun = "fracture reference"},
          {.key = "fluid", .type = T::choice, .access = enum_choice<&S::fluid>(), .bounds = {},
           .doc = "sealed: the fluid's points evolve during the phase; drained: each keeps its "
                  "initial density and the inflows wait until the phase ends",
           .choices = "sealed|drained", .choice_noun = "in-situ fluid"},
      }};
  return s;
}

const Section<OutputSpec>& output_params() {
  using S = OutputSpec;
  static const Section<S> s{
      "output", "output",
      {
          {.key = "frame_every", .type = T::integer, .access = &S::frame_every,
           .bounds = {B::non_negative},
           .doc = "steps between VTU frames; 0: only the first and last"},
          {.key = "series_every", .type = T::integer, .access = &S::series_every,
           .bounds = {B::non_negative},
           .doc = "steps between CSV rows", .default_text = "frame_every"},
          {.key = "checkpoint_every", .type = T::integer, .access = &S::checkpoint_every,
           .bounds = {B::non_negative},
           .doc = "steps (static: iterations) between checkpoints (DIR/checkpoint.h5); 0: none"},
          {.key = "checkpoint_wall_seconds", .type = T::number, .access = &S::checkpoint_wall_seconds,
           .bounds = {B::non_negative},
           .doc = "wall-clock seconds between checkpoints; 0: none"},
          {.key = "fields", .type = T::strings, .access = {}, .bounds = {},
           .doc = "fields written to the frames, each at most once", .default_text = "all"},
      }};
  return s;
}

}  // namespace perifrac::case_detail

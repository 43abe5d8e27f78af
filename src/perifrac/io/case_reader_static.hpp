#pragma once
// Private to the case reader: the keys of the quasi-static path: `time.solver` with its
// tolerance and iteration limit, face pressures on boundary conditions, and `apertures`.
#include <string>

#include "perifrac/spec/case_spec.hpp"
#include "perifrac/io/case_yaml_util.hpp"

namespace perifrac::case_detail {

// Reads `solver`, `tolerance` and `max_iterations` of the `time` map. The keys that
// belong to the other solver are errors (static: steps, end_time, dt; dynamic:
// tolerance, max_iterations). Returns true for the static solver.
bool read_solver(const CaseContext& ctx, const MapView& time, TimeSpec& spec);

// `pressure: {value, face, normal}` of a boundary condition (2D only). The entry may
// then hold only name, body and ramp_steps: the face selects its own points.
void read_face_pressure(const CaseContext& ctx, const MapView& bc, int dimension,
                        BoundarySpec& spec);

// The top-level `apertures` list; names must be unique.
void read_apertures(const CaseContext& ctx, const MapView& root, int dimension, CaseSpec& spec);

// Resolved-case text: the `apertures:` section, and the pressure lines of a boundary.
std::string apertures_yaml(const CaseSpec& spec);
std::string face_pressure_yaml(const BoundarySpec& bc, int dimension);

// Checks that static runs only meet what the static solver can honour (no fluids,
// no prescribed velocities, no ramps), reporting at the offending key.
void check_static_case(const CaseContext& ctx, const MapView& root, const CaseSpec& spec);

}  // namespace perifrac::case_detail

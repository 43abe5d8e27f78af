#pragma once
// A fluid whose region overlaps a body's is a case error (issue 20, part 4): its points
// inside the solid start as a leak (validation: 128 points inside the rock at step 0 were
// once accepted). Both `check` and `run` refuse it, with the fluid's place in the file.
#include "perifrac/fluid/fluid_system.hpp"
#include "perifrac/spec/case_spec.hpp"

namespace perifrac {

// Throws InputError at the first fluid with a point strictly inside some body's region (a
// millionth of the fluid's spacing; on a face is not inside), naming the body, the count
// and the first point.
template <int D>
void refuse_fluid_inside_bodies(const CaseSpec& spec, const FluidSystem<D>& fluid);

}  // namespace perifrac

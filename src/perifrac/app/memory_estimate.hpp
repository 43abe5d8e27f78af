#pragma once
// The memory a case will need, estimated before anything large is allocated (issue 20,
// part 4): a case that cannot fit is refused with the estimate (exit 2) instead of dying in
// an allocation minutes later (10 million points once ended in an uncaught bad_alloc).
#include <cstddef>

#include "perifrac/solid/body_lattice.hpp"
#include "perifrac/spec/case_spec.hpp"

namespace perifrac {

struct MemoryEstimate {
  double points = 0;  // at most: each body's bounding box filled with its lattice
  double bonds = 0;   // bond halves: points x a full family
  double bytes = 0;   // the peak while the bonds are built
};

MemoryEstimate estimate_memory(const CaseSpec& spec, const LatticePlan& plan);

// Bytes the system can still give (MemAvailable of /proc/meminfo; 0 if unknown).
std::size_t available_memory();

// Throws InputError (at the largest body), giving the estimate and the limit, when the
// estimate exceeds the available memory or `limit` bytes (--max-memory; 0: none).
void refuse_oversized_case(const CaseSpec& spec, const LatticePlan& plan, std::size_t limit = 0);

}  // namespace perifrac

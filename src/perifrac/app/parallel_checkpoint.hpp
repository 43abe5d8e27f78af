#pragma once
// A distributed run's state written by every rank at once into a parallel checkpoint writer
// (io/checkpoint_file.hpp, parallel HDF5): the same file the gather to rank 0 writes
// (rank_state.hpp), the whole store in its serial order, but each rank puts its own rows
// there, so no rank holds the whole state and the writing is shared.
#include <cstdint>
#include <vector>

#include "perifrac/app/simulation.hpp"
#include "perifrac/io/checkpoint_file.hpp"

namespace perifrac {

// Collective. The state (Simulation::visit_state), then the bonds' whole offsets and
// `partner_ids` (this rank's bond partners by global id, in its CSR order).
template <int D>
void write_distributed_state(const Simulation<D>& sim, CheckpointWriter& file,
                             const std::vector<std::int64_t>& partner_ids);

}  // namespace perifrac

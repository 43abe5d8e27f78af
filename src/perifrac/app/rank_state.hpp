#pragma once
// Checkpoints of a distributed run (app/checkpoint.cpp): the file is the one a serial run
// writes, the whole store in its serial order, so that a run checkpointed at one rank
// count restarts at any other. Writing, every rank hands its owned rows to rank 0, which
// places them at their serial index; reading, every rank reads the whole file and keeps
// the rows of its share (owned and ghosts) and its owned points' bond flags.
#include <memory>
#include <vector>

#include "perifrac/app/simulation.hpp"
#include "perifrac/app/state_visitor.hpp"

namespace perifrac {

// Around the file's writer (`file`: rank 0's; null on the others). Collective: every rank
// visits the same entries.
template <int D>
std::unique_ptr<StateVisitor<D>> gathering_visitor(const Simulation<D>& sim, StateVisitor<D>* file);

// Around the file's reader; `whole_offset` the stored bond offsets of the whole store.
template <int D>
std::unique_ptr<StateVisitor<D>> scattering_visitor(const Simulation<D>& sim, StateVisitor<D>& file,
                                                    std::vector<std::int64_t> whole_offset);

// The whole store's bond offsets and partners by global id (rank 0 gets them; collective),
// from this rank's partner ids in its CSR order.
template <int D>
void gather_bonds(const Simulation<D>& sim, const std::vector<std::int64_t>& local_partner_ids,
                  std::vector<std::int64_t>& offset, std::vector<std::int64_t>& partner_ids);

}  // namespace perifrac

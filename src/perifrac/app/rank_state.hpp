#pragma once
// Checkpoints of a distributed run (app/checkpoint.cpp): the file is the one a serial run
// writes, the whole store in its serial order, so that a run checkpointed at one rank
// count restarts at any other. Writing without parallel HDF5, every rank hands its owned
// rows to rank 0, which places them at their serial index (with it: parallel_checkpoint.hpp);
// reading, every rank reads the rows of its share (owned, ghosts, images) and its owned
// points' bond entries.
#include <memory>
#include <string>
#include <vector>

#include "perifrac/app/simulation.hpp"
#include "perifrac/app/state_visitor.hpp"
#include "perifrac/io/checkpoint_file.hpp"

namespace perifrac {

// The kinds of a checkpoint's arrays, as a distributed run holds them:
// one row per point of the whole store ("solid/points/...": owned rows, ghosts, images);
bool is_point_array(const std::string& name);
// one entry per bond half in the families' order (flags, peak and in-situ stretch; the
// in-situ stretches empty until the phase ends);
bool is_bond_array(const std::string& name);
// held whole and alike by every rank, rank 0's written and read by all: the crack flow's
// masses by bond (its cells are gathered to every rank, coupling/crack_faces.hpp), the fluid
// of points and its walls (advanced whole on every rank on the whole solid's view,
// sync/whole_solid_view.hpp: their indices are the one-rank run's);
bool is_replicated_array(const std::string& name);
// of the owned points alone (the relaxation's, empty until its first iteration; the contact
// list's build positions, empty until its first build).
bool is_owned_array(const std::string& name);

// A state entry's element type and columns in the file (a vector: D doubles; a tensor:
// D x D, column-major), and its values as such elements.
template <typename T>
struct FileRows {
  using Element = T;
  static constexpr std::size_t columns = 1;
  static const T* data(const std::vector<T>& v) { return v.data(); }
};
template <int D>
struct FileRows<Vec<D>> {
  using Element = double;
  static constexpr std::size_t columns = D;
  static const double* data(const std::vector<Vec<D>>& v) { return v.empty() ? nullptr : v.front().data(); }
};
template <int D>
struct FileRows<Mat<D>> {
  using Element = double;
  static constexpr std::size_t columns = D * D;
  static const double* data(const std::vector<Mat<D>>& v) { return v.empty() ? nullptr : v.front().data(); }
};

// Around the file's writer (`file`: rank 0's; null on the others). Collective: every rank
// visits the same entries.
template <int D>
std::unique_ptr<StateVisitor<D>> gathering_visitor(const Simulation<D>& sim, StateVisitor<D>* file);

// Around the file's reader: each rank reads its own rows (read_rows) of the point and bond
// arrays; `whole` (a reader of whole entries) the arrays every rank holds alike and the
// scalars; `whole_offset` the stored bond offsets of the whole store.
template <int D>
std::unique_ptr<StateVisitor<D>> scattering_visitor(const Simulation<D>& sim, const CheckpointReader& file,
                                                    StateVisitor<D>& whole, std::vector<std::int64_t> whole_offset);

// The file rows of this rank's first `rows` held points (their serial indices), one run each.
template <int D>
std::vector<CheckpointRowRun> share_rows(const Simulation<D>& sim, std::size_t rows);
// The file rows of this rank's owned families: each at its whole offset.
template <int D>
std::vector<CheckpointRowRun> family_rows(const Simulation<D>& sim, const std::vector<std::int64_t>& whole_offset);

// The whole store's bond offsets and partners by global id (rank 0 gets them; collective),
// from this rank's partner ids in its CSR order.
template <int D>
void gather_bonds(const Simulation<D>& sim, const std::vector<std::int64_t>& local_partner_ids,
                  std::vector<std::int64_t>& offset, std::vector<std::int64_t>& partner_ids);

}  // namespace perifrac

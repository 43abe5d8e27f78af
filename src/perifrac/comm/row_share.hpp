#pragma once
// A replicated array's rows divided among the ranks of a distributed run: each rank
// computes one block of consecutive rows, then the blocks are all-gathered in place, so that
// every rank again holds every row, the bits of the rank that computed it. Used by the fluid
// of points, which every rank holds whole (docs/parallel.md): a rank's Verlet filter keeps
// only its block's families (the others stay empty, so the sweeps pass over them at no
// cost), and after each sweep the rows it wrote are gathered; a point's sums are the
// one-rank run's, whichever rank sums them. The blocks are balanced by candidate bonds at
// every Verlet rebuild (the candidates are the same on every rank, so are the blocks). On
// one rank (the default) every row is this rank's and the gathers do nothing.
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "perifrac/comm/communicator.hpp"

namespace perifrac {

// The first row of each of `ranks` blocks of consecutive rows (and n at the end) with
// about the same work each: a row's entries in the CSR `offset` plus `row_cost`.
std::vector<std::int64_t> balanced_row_blocks(const std::vector<std::int64_t>& offset, int ranks,
                                              std::int64_t row_cost);

class RowShare {
 public:
  RowShare() = default;
  explicit RowShare(const Communicator& comm) : comm_(&comm) {}

  bool divided() const { return comm_ && comm_->distributed(); }
  // Blocks of the rows `offset` (a CSR of n rows: offset has n + 1 entries) with about the
  // same number of candidates each (a row also counts kRowCost for its own work).
  void balance(const std::vector<std::int64_t>& offset);
  // This rank's rows of n points (every row on one rank).
  std::pair<long, long> rows(long n) const {
    if (!divided()) return {0, n};
    check(n);
    return {static_cast<long>(first_[comm_->rank()]), static_cast<long>(first_[comm_->rank() + 1])};
  }
  // Every rank's rows of `field` (one entry per point; trivially copyable entries) to all.
  template <typename T>
  void gather(std::vector<T>& field) const {
    if (!divided()) return;
    check(static_cast<long>(field.size()));
    comm_->all_gather_rows(field.data(), sizeof(T), first_);
  }
  // The same for a field with an entry per bond of a CSR over the points (`offset`): every
  // rank's rows' bonds.
  template <typename T>
  void gather_bonds(std::vector<T>& field, const std::vector<std::int64_t>& offset) const {
    if (!divided() || offset.empty()) return;  // no CSR yet: nothing to gather
    check(static_cast<long>(offset.size()) - 1);
    std::vector<std::int64_t> first(first_.size());
    for (std::size_t r = 0; r < first_.size(); ++r) first[r] = offset[static_cast<std::size_t>(first_[r])];
    comm_->all_gather_rows(field.data(), sizeof(T), first);
  }

 private:
  static constexpr std::int64_t kRowCost = 8;
  void check(long n) const {
    if (first_.empty() || first_.back() != n)
      throw std::logic_error("row share: the rows changed without a rebalance");
  }
  const Communicator* comm_ = nullptr;
  std::vector<std::int64_t> first_;  // rank r's rows: [first_[r], first_[r + 1])
};

}  // namespace perifrac

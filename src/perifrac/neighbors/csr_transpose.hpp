#pragma once
// Transpose of a CSR adjacency (rows -> columns), in parallel and deterministic.
// Used by the fluid-solid coupling to turn the per-fluid-point wall families into
// per-solid-point lists, so that sums over a solid point's fluid partners are gathers
// (no atomics, no races) that add in the same order as a serial scatter over the rows.
#include <cstdint>
#include <vector>

#include "perifrac/core/types.hpp"

namespace perifrac {

struct CsrTranspose {
  std::vector<std::int64_t> offset;  // size columns + 1
  std::vector<std::int64_t> entry;   // index k into the original partner array
  std::vector<Index> row;            // the row k belongs to; ascending within a column
  std::vector<std::int64_t> scratch;  // per thread and column: counts, then cursors
};

// Builds `out` from (offset, partner) over `rows` rows whose partners are < `columns`
// (entries >= columns are skipped). Within a column the entries come in ascending row
// order (ascending k), whatever the number of threads. A counting sort: each thread
// counts the columns of its own block of rows, the blocks' counts are laid out one after
// the other per column, then each thread fills its own slots. O(entries + threads x
// columns) work and threads x columns scratch.
void transpose_csr(const std::vector<std::int64_t>& offset, const std::vector<Index>& partner,
                   std::size_t columns, CsrTranspose& out);

}  // namespace perifrac

#include "perifrac/neighbors/csr_transpose.hpp"

#include <omp.h>

namespace perifrac {

void transpose_csr(const std::vector<std::int64_t>& offset, const std::vector<Index>& partner,
                   std::size_t columns, CsrTranspose& out) {
  const long n = offset.empty() ? 0 : static_cast<long>(offset.size()) - 1;
  const long nc = static_cast<long>(columns);
  out.offset.assign(columns + 1, 0);
  if (n == 0) {  // no rows (offset may even be empty): every column is empty
    out.entry.clear();
    out.row.clear();
    return;
  }
  const int most = omp_get_max_threads();
  out.scratch.assign(static_cast<std::size_t>(most) * columns, 0);
  const std::int64_t* off = offset.data();
  const Index* part = partner.data();
  std::int64_t* col_off = out.offset.data();
  std::int64_t* scratch = out.scratch.data();
  // Skipped entries (partner >= columns) make the output shorter than the input.
  std::int64_t kept = 0;
#pragma omp parallel num_threads(most)
  {
    const long threads = omp_get_num_threads(), t = omp_get_thread_num();
    const long lo = n * t / threads, hi = n * (t + 1) / threads;  // this thread's rows
    std::int64_t* mine = scratch + t * nc;
    for (std::int64_t k = off[lo]; k < off[hi]; ++k)
      if (part[k] < nc) ++mine[part[k]];
#pragma omp barrier
#pragma omp for schedule(static)
    for (long c = 0; c < nc; ++c) {
      std::int64_t total = 0;
      for (long s = 0; s < threads; ++s) total += scratch[s * nc + c];
      col_off[c + 1] = total;
    }
#pragma omp single
    {
      for (long c = 0; c < nc; ++c) col_off[c + 1] += col_off[c];
      kept = col_off[nc];
      out.entry.resize(static_cast<std::size_t>(kept));
      out.row.resize(static_cast<std::size_t>(kept));
    }
    // Cursors: thread s's first slot in column c follows the slots of threads < s.
#pragma omp for schedule(static)
    for (long c = 0; c < nc; ++c) {
      std::int64_t at = col_off[c];
      for (long s = 0; s < threads; ++s) {
        const std::int64_t count = scratch[s * nc + c];
        scratch[s * nc + c] = at;
        at += count;
      }
    }
    std::int64_t* entry = out.entry.data();
    Index* row = out.row.data();
    for (long i = lo; i < hi; ++i)
      for (std::int64_t k = off[i]; k < off[i + 1]; ++k) {
        if (part[k] >= nc) continue;
        const std::int64_t slot = mine[part[k]]++;
        entry[slot] = k;
        row[slot] = static_cast<Index>(i);
      }
  }
}

}  // namespace perifrac

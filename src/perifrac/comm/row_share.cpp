#include "perifrac/comm/row_share.hpp"

namespace perifrac {

std::vector<std::int64_t> balanced_row_blocks(const std::vector<std::int64_t>& offset, int ranks,
                                              std::int64_t row_cost) {
  const std::int64_t n = offset.empty() ? 0 : static_cast<std::int64_t>(offset.size()) - 1;
  const auto work_before = [&](std::int64_t row) { return (offset[row] - offset[0]) + row_cost * row; };
  const std::int64_t total = n > 0 ? work_before(n) : 0;
  std::vector<std::int64_t> first(static_cast<std::size_t>(ranks) + 1, n);
  first[0] = 0;
  // Rank r's block starts at the first row whose preceding work reaches total r / P.
  std::int64_t row = 0;
  for (int r = 1; r < ranks; ++r) {
    const std::int64_t target = total / ranks * r + total % ranks * r / ranks;
    while (row < n && work_before(row) < target) ++row;
    first[r] = row;
  }
  return first;
}

void RowShare::balance(const std::vector<std::int64_t>& offset) {
  if (divided()) first_ = balanced_row_blocks(offset, comm_->size(), kRowCost);
}

}  // namespace perifrac

// transpose_csr must give every column's entries in ascending row order, the same for
// any thread count (the fluid-solid coupling relies on it for bit-identical sums).
#include <gtest/gtest.h>
#include <omp.h>

#include <random>

#include "perifrac/neighbors/csr_transpose.hpp"

namespace perifrac {
namespace {

// A random CSR: `rows` rows of 0..12 partners in [0, columns + 3) (some out of range).
void random_csr(long rows, long columns, unsigned seed, std::vector<std::int64_t>& offset,
                std::vector<Index>& partner) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> count(0, 12);
  std::uniform_int_distribution<Index> column(0, static_cast<Index>(columns + 2));
  offset.assign(1, 0);
  partner.clear();
  for (long i = 0; i < rows; ++i) {
    const int c = count(rng);
    for (int k = 0; k < c; ++k) partner.push_back(column(rng));
    offset.push_back(static_cast<std::int64_t>(partner.size()));
  }
}

TEST(CsrTranspose, MatchesSerialScatterOrder) {
  std::vector<std::int64_t> offset;
  std::vector<Index> partner;
  const long rows = 5000, columns = 700;
  random_csr(rows, columns, 11u, offset, partner);
  // Reference: the serial scatter, row by row.
  std::vector<std::vector<std::int64_t>> expected(columns);
  for (long i = 0; i < rows; ++i)
    for (std::int64_t k = offset[i]; k < offset[i + 1]; ++k)
      if (partner[k] < columns) expected[partner[k]].push_back(k);
  for (int threads : {1, 2, 3, 7}) {
    omp_set_num_threads(threads);
    CsrTranspose t;
    transpose_csr(offset, partner, static_cast<std::size_t>(columns), t);
    ASSERT_EQ(t.offset.size(), static_cast<std::size_t>(columns + 1));
    for (long c = 0; c < columns; ++c) {
      const std::vector<std::int64_t> got(t.entry.begin() + t.offset[c], t.entry.begin() + t.offset[c + 1]);
      ASSERT_EQ(got, expected[c]) << "column " << c << ", " << threads << " threads";
      for (std::int64_t s = t.offset[c]; s < t.offset[c + 1]; ++s) {
        const std::int64_t k = t.entry[s];
        const Index i = t.row[s];
        EXPECT_TRUE(offset[i] <= k && k < offset[i + 1]);  // the entry's own row
      }
    }
  }
  omp_set_num_threads(1);
}

TEST(CsrTranspose, EmptyInputs) {
  CsrTranspose t;
  transpose_csr({}, {}, 4, t);
  EXPECT_EQ(t.offset, std::vector<std::int64_t>(5, 0));
  EXPECT_TRUE(t.entry.empty());
  transpose_csr({0, 0, 0}, {}, 0, t);
  EXPECT_EQ(t.offset.size(), 1u);
}

}  // namespace
}  // namespace perifrac

#pragma once
// Test support: two runs' results compared bit for bit (restart, threads, stages).
#include <gtest/gtest.h>

#include <cstring>

#include "solver/simulation.hpp"

namespace fracsph::testing {

inline bool bitwise_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Both ok; every series value and every scalar of A (but wall_seconds) bit-identical in B; the
// same dt_limit.
inline void expect_identical(const solver::RunResult& a, const solver::RunResult& b) {
  ASSERT_EQ(a.status, "ok") << a.reason;
  ASSERT_EQ(b.status, "ok") << b.reason;
  ASSERT_EQ(a.series.columns, b.series.columns);
  ASSERT_EQ(a.series.rows.size(), b.series.rows.size());
  for (std::size_t r = 0; r < a.series.rows.size(); ++r)
    for (std::size_t c = 0; c < a.series.columns.size(); ++c)
      ASSERT_TRUE(bitwise_equal(a.series.rows[r][c], b.series.rows[r][c]))
          << "row " << r << " column " << a.series.columns[c] << ": " << a.series.rows[r][c] << " vs "
          << b.series.rows[r][c];
  for (const auto& [k, v] : a.scalars) {
    if (k == "wall_seconds") continue;
    ASSERT_TRUE(b.scalars.count(k)) << k;
    EXPECT_TRUE(bitwise_equal(v, b.scalars.at(k))) << k << ": " << v << " vs " << b.scalars.at(k);
  }
  EXPECT_EQ(a.texts.at("dt_limit"), b.texts.at("dt_limit"));
}

}  // namespace fracsph::testing

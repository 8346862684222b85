#pragma once
// A sampled time series: named columns, one row per sample.
#include <string>
#include <vector>

namespace fracsph::solver {

struct TimeSeries {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  [[nodiscard]] int column(const std::string& name) const {
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == name) return static_cast<int>(c);
    return -1;
  }
};

}  // namespace fracsph::solver

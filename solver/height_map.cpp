#include "solver/height_map.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/io_hdf5.hpp"

namespace fracsph::solver {

namespace {
// The HDF5 format signature at the start of the file (where every file HDF5 writes has its
// superblock, unless a user block was reserved before it).
bool is_hdf5(std::ifstream& in) {
  static constexpr char kSignature[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  char head[8] = {};
  in.read(head, sizeof head);
  const bool hdf5 = in.gcount() == sizeof head && std::memcmp(head, kSignature, sizeof head) == 0;
  in.clear();
  in.seekg(0);
  return hdf5;
}

HeightMap check_values(const std::string& path, const std::string& where, HeightMap m) {
  for (std::size_t k = 0; k < m.h.size(); ++k)
    if (!std::isfinite(m.h[k]))
      throw HeightMapError(path + ": " + where + " row " + std::to_string(k / static_cast<std::size_t>(m.nx) + 1) +
                           ", value " + std::to_string(k % static_cast<std::size_t>(m.nx) + 1) +
                           " is not a finite number");
  if (m.nx < 2 || m.ny < 2)
    throw HeightMapError(path + ": " + where + " " + std::to_string(m.ny) + " rows of " + std::to_string(m.nx) +
                         " values; a height map needs at least 2 rows of 2");
  return m;
}

HeightMap read_hdf5_map(const std::string& path) {
  Grid2D g;
  try {
    g = read_grid_2d(path, "", kMaxHeightMapBytes / sizeof(double));
  } catch (const std::runtime_error& e) {
    throw HeightMapError(e.what());
  }
  HeightMap m;
  m.nx = static_cast<long>(g.cols);
  m.ny = static_cast<long>(g.rows);
  m.h = std::move(g.values);
  return check_values(path, "dataset '" + g.name + "':", std::move(m));
}
}  // namespace

HeightMap read_height_map(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw HeightMapError(path + ": cannot be read (" +
                         (ec ? ec.message() : std::filesystem::exists(path) ? "not a regular file" : "no such file") +
                         ")");
  if (const auto size = std::filesystem::file_size(path, ec); !ec && size > kMaxHeightMapBytes)
    throw HeightMapError(path + ": " + std::to_string(size) + " bytes, more than a height map may be (" +
                         std::to_string(kMaxHeightMapBytes) + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw HeightMapError(path + ": cannot be read (" + std::string(std::strerror(errno)) + ")");
  if (is_hdf5(in)) return read_hdf5_map(path);
  HeightMap m;
  std::string line;
  for (long number = 1; std::getline(in, line); ++number) {
    if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 byte-order mark
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::vector<double> row;
    std::stringstream fields(line);
    std::string field;
    for (long k = 1; std::getline(fields, field, ','); ++k) {
      const auto a = field.find_first_not_of(" \t\r"), b = field.find_last_not_of(" \t\r");
      const std::string text = a == std::string::npos ? "" : field.substr(a, b - a + 1);
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
        throw HeightMapError(path + ":" + std::to_string(number) + ": value " + std::to_string(k) + " '" + text +
                             "' is not a finite number (heights are comma-separated numbers)");
      row.push_back(v);
    }
    if (m.ny == 0) m.nx = static_cast<long>(row.size());
    if (static_cast<long>(row.size()) != m.nx)
      throw HeightMapError(path + ":" + std::to_string(number) + ": " + std::to_string(row.size()) +
                           " values, the first row has " + std::to_string(m.nx) + " (every row must be as long)");
    m.h.insert(m.h.end(), row.begin(), row.end());
    ++m.ny;
  }
  if (m.nx < 2 || m.ny < 2)
    throw HeightMapError(path + ": " + std::to_string(m.ny) + " rows of " + std::to_string(m.nx) +
                         " values; a height map needs at least 2 rows of 2");
  return m;
}

double height_at(const HeightMap& m, double x, double y) {
  const double fx = std::floor(x), fy = std::floor(y), tx = x - fx, ty = y - fy;
  auto at = [&](double i, double j) {
    const long a = ((static_cast<long>(i) % m.nx) + m.nx) % m.nx, b = ((static_cast<long>(j) % m.ny) + m.ny) % m.ny;
    return m.h[static_cast<std::size_t>(b * m.nx + a)];
  };
  return (1 - tx) * (1 - ty) * at(fx, fy) + tx * (1 - ty) * at(fx + 1, fy) + (1 - tx) * ty * at(fx, fy + 1) +
         tx * ty * at(fx + 1, fy + 1);
}

}  // namespace fracsph::solver

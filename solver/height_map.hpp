#pragma once
// A wall surface from a file (wall.surface height_map): a CSV grid of heights, one row per y,
// the values of a row along x (the slope), in the file's length unit; or an HDF5 file (told by
// its signature) holding the same grid as a 2-D dataset, rows × values per row. The map is taken as
// periodic on its box (nx × ny cells of `spacing`), so it tiles a wall of any size; along a
// periodic wall its period must divide the wall's.
#include <stdexcept>
#include <string>
#include <vector>

namespace fracsph::solver {

// What is wrong with a height-map file; the message names the file and, where it can, the line.
class HeightMapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct HeightMap {
  long nx = 0, ny = 0;    // values per row (x), rows (y)
  std::vector<double> h;  // row-major: h[j * nx + i], in the file's unit
};

inline constexpr unsigned long long kMaxHeightMapBytes = 64ull * 1024 * 1024;

// Reads PATH, a regular file of at most kMaxHeightMapBytes: comma-separated finite numbers, every
// row as long as the first, at least 2 × 2; blank lines and lines starting with '#' are skipped.
// An HDF5 file gives the root group's only 2-D numeric dataset, or the one named "height" among
// several (at most kMaxHeightMapBytes / 8 values). Throws HeightMapError.
HeightMap read_height_map(const std::string& path);

// The height at (x, y), in the map's unit, with x and y in units of its cell: bilinear between
// the four nearest values, periodic on the map.
double height_at(const HeightMap& m, double x, double y);

}  // namespace fracsph::solver

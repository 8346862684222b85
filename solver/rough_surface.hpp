#pragma once
// Rough wall surfaces (issue 16): a Gaussian random self-affine surface, periodic on its box.
// Fracture walls measured by profilometry are self-affine with a Hurst exponent of about 0.8:
// their power spectrum falls as q^-2(1+H) above a roll-off wave number and is flat below it.
// The surface is a sum of Fourier modes of the box (wave vectors 2π (m/Lx, n/Ly), up to the
// lattice's Nyquist limit), amplitudes from that spectrum, phases from a seeded generator whose
// output is fixed by the C++ standard (std::mt19937_64, turned into doubles by hand), scaled to
// the requested RMS over the lattice columns. Same seed, same box: the same surface everywhere.
#include <complex>
#include <cstdint>
#include <vector>

namespace fracsph::solver {

struct SelfAffineSpec {
  double hurst = 0.8;    // H in (0, 1]
  double rms = 1.0;      // RMS height over the columns, in h
  double rolloff = 8.0;  // roll-off wavelength, in h: the spectrum is flat for longer waves
  std::uint64_t seed = 1;
};

// Heights on a periodic grid of nx × ny columns at ((i + 1/2) Δ, (j + 1/2) Δ): the
// periods are nx Δ and ny Δ. Index i * ny + j.
class SelfAffineSurface {
 public:
  SelfAffineSurface(const SelfAffineSpec& spec, long nx, long ny, double spacing);
  [[nodiscard]] const std::vector<double>& heights() const { return heights_; }
  [[nodiscard]] double at(long i, long j) const { return heights_[static_cast<std::size_t>(i * ny_ + j)]; }
  // The same surface at any point, in the grid's coordinates (column (i, j) at ((i + 1/2) Δ,
  // (j + 1/2) Δ)); a direct sum over the modes, for tests.
  [[nodiscard]] double height(double x, double y) const;
  [[nodiscard]] long nx() const { return nx_; }
  [[nodiscard]] long ny() const { return ny_; }

 private:
  struct Mode {
    double kx, ky;
    std::complex<double> c;  // amplitude × e^{i phase}, scaled to the RMS
  };
  long nx_, ny_;
  std::vector<Mode> modes_;
  std::vector<double> heights_;
  double mean_ = 0.0;  // removed from the grid (rounding), and from height() alike
};

// Of heights on a periodic grid (index i * ny + j) of spacing Δ: the RMS about the mean, and the
// roughness ratio r = true area / projected area, Σ sqrt(1 + |∇h|²) / N with ∇h by central
// differences (Wenzel's r of cos θ* = r cos θ).
struct RoughnessStats {
  double mean = 0.0, rms = 0.0, ratio = 1.0;
};
RoughnessStats roughness_of(const std::vector<double>& heights, long nx, long ny, double spacing);

}  // namespace fracsph::solver

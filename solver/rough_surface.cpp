#include "solver/rough_surface.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace fracsph::solver {

namespace {
// A double in [0, 1) from the top 53 bits: the same on every standard library (the
// distributions of <random> are not).
double unit(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }
}  // namespace

SelfAffineSurface::SelfAffineSurface(const SelfAffineSpec& spec, long nx, long ny, double spacing)
    : nx_(nx), ny_(ny) {
  if (nx < 2 || ny < 2 || !(spacing > 0.0))
    throw std::invalid_argument("self-affine surface: a grid of at least 2 x 2");
  if (!(spec.hurst > 0.0 && spec.hurst <= 1.0) || !(spec.rms >= 0.0) || !(spec.rolloff > 0.0))
    throw std::invalid_argument("self-affine surface: H in (0, 1], rms >= 0, roll-off > 0");
  const double two_pi = 2.0 * std::numbers::pi, lx = static_cast<double>(nx) * spacing,
               ly = static_cast<double>(ny) * spacing, q0 = two_pi / spec.rolloff;
  std::mt19937_64 gen(spec.seed);
  // Half of the modes (the other half are their complex conjugates): m in [0, nx/2], n in
  // (-ny/2, ny/2], without (0, 0) and without n <= 0 at m = 0. The Nyquist modes are left out.
  for (long m = 0; 2 * m < nx; ++m)
    for (long n = -(ny - 1) / 2; 2 * n < ny; ++n) {
      if (m == 0 && n <= 0) continue;
      const double kx = two_pi * static_cast<double>(m) / lx, ky = two_pi * static_cast<double>(n) / ly;
      const double q = std::max(std::hypot(kx, ky), q0);
      const double amplitude = std::pow(q, -(1.0 + spec.hurst));  // √ of the spectrum q^-2(1+H)
      const double phase = two_pi * unit(gen);
      modes_.push_back({kx, ky, std::polar(amplitude, phase)});
    }
  // The grid by a separable sum: B(m, j) = Σ_n c(m, n) e^{i ky_n y_j}, then
  // h(i, j) = 2 Re Σ_m e^{i kx_m x_i} B(m, j) (each mode and its conjugate).
  const long mmax = (nx - 1) / 2, nmin = -(ny - 1) / 2, nmax = (ny - 1) / 2;
  const long cols = nmax - nmin + 1;
  std::vector<std::complex<double>> c(static_cast<std::size_t>((mmax + 1) * cols));
  for (const Mode& md : modes_) {
    const long m = std::lround(md.kx * lx / two_pi), n = std::lround(md.ky * ly / two_pi);
    c[static_cast<std::size_t>(m * cols + (n - nmin))] = md.c;
  }
  std::vector<std::complex<double>> b(static_cast<std::size_t>((mmax + 1) * ny));
  for (long m = 0; m <= mmax; ++m)
    for (long j = 0; j < ny; ++j) {
      const double y = (static_cast<double>(j) + 0.5) * spacing;
      std::complex<double> sum = 0.0;
      for (long n = nmin; n <= nmax; ++n)
        sum += c[static_cast<std::size_t>(m * cols + (n - nmin))] *
               std::polar(1.0, two_pi * static_cast<double>(n) / ly * y);
      b[static_cast<std::size_t>(m * ny + j)] = sum;
    }
  heights_.assign(static_cast<std::size_t>(nx * ny), 0.0);
  for (long i = 0; i < nx; ++i) {
    const double x = (static_cast<double>(i) + 0.5) * spacing;
    for (long m = 0; m <= mmax; ++m) {
      const std::complex<double> e = std::polar(1.0, two_pi * static_cast<double>(m) / lx * x);
      for (long j = 0; j < ny; ++j)
        heights_[static_cast<std::size_t>(i * ny + j)] += 2.0 * std::real(e * b[static_cast<std::size_t>(m * ny + j)]);
    }
  }
  // To the requested RMS; the mean of these modes over the grid is zero but for rounding.
  const RoughnessStats st = roughness_of(heights_, nx, ny, spacing);
  const double scale = st.rms > 0.0 ? spec.rms / st.rms : 0.0;
  for (double& h : heights_) h = (h - st.mean) * scale;
  for (Mode& md : modes_) md.c *= scale;
  mean_ = st.mean * scale;
}

double SelfAffineSurface::height(double x, double y) const {
  // Grid coordinates: column centres at (i + 1/2) Δ, as the grid was sampled.
  double h = 0.0;
  for (const Mode& md : modes_) h += 2.0 * std::real(md.c * std::polar(1.0, md.kx * x + md.ky * y));
  return h - mean_;
}

RoughnessStats roughness_of(const std::vector<double>& h, long nx, long ny, double spacing) {
  RoughnessStats st;
  const auto n = static_cast<double>(h.size());
  if (h.size() != static_cast<std::size_t>(nx * ny) || h.empty()) return st;
  for (double v : h) st.mean += v / n;
  double var = 0.0, area = 0.0;
  auto at = [&](long i, long j) {
    i = (i % nx + nx) % nx;
    j = (j % ny + ny) % ny;
    return h[static_cast<std::size_t>(i * ny + j)];
  };
  for (long i = 0; i < nx; ++i)
    for (long j = 0; j < ny; ++j) {
      const double d = at(i, j) - st.mean;
      var += d * d / n;
      const double gx = (at(i + 1, j) - at(i - 1, j)) / (2.0 * spacing),
                   gy = (at(i, j + 1) - at(i, j - 1)) / (2.0 * spacing);
      area += std::sqrt(1.0 + gx * gx + gy * gy) / n;
    }
  st.rms = std::sqrt(var);
  st.ratio = area;
  return st;
}

}  // namespace fracsph::solver

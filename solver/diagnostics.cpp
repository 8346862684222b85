#include "solver/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "solver/kernel.hpp"

namespace fracsph::solver {

std::array<double, 3> fluid_centre_of_mass(const Particles& p) {
  std::array<double, 3> c{0.0, 0.0, 0.0};
  const std::size_t nf = p.n_fluid();
  if (nf == 0) return c;
  for (std::size_t i = 0; i < nf; ++i) {
    c[0] += p.x[i];
    c[1] += p.y[i];
    c[2] += p.z[i];
  }
  for (double& v : c) v /= static_cast<double>(nf);
  return c;
}

DropSize drop_size(const Particles& p, const std::array<double, 3>& c) {
  DropSize out;
  const std::size_t nf = p.n_fluid();
  if (nf == 0) return out;
  double rg2 = 0.0;
  for (std::size_t i = 0; i < nf; ++i) {
    const double dx = p.x[i] - c[0], dy = p.y[i] - c[1], dz = p.z[i] - c[2];
    rg2 += dx * dx + dy * dy + dz * dz;
  }
  out.gyration_radius = std::sqrt(rg2 / static_cast<double>(nf));
  double radius = std::sqrt(5.0 / 3.0) * out.gyration_radius;
  for (int iter = 0; iter < 4; ++iter) {
    const double inner = radius - kernel_support;
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < nf; ++i) {
      const double dx = p.x[i] - c[0], dy = p.y[i] - c[1], dz = p.z[i] - c[2];
      if (dx * dx + dy * dy + dz * dz < inner * inner) {
        sum += p.rho[i];
        ++count;
      }
    }
    if (count == 0) break;  // a drop smaller than 1 h has no interior: keep the R_g estimate
    out.interior_density = sum / static_cast<double>(count);
    out.interior_count = count;
    radius = std::cbrt(3.0 * static_cast<double>(nf) / (4.0 * std::numbers::pi * out.interior_density));
  }
  out.radius = radius;
  return out;
}

namespace {
// The conservative pair force of fluid pair i, j at distance r along e_ij (m = 1, repulsion
// positive): the pressure part of eq. (1) and the cohesion pair force (eq. 3, or
// density_difference's pair part). pi_rho2 = P_i / ρ_i².
inline double central_pair_force(const Particles& p, const ForceModel& m, std::size_t i, std::uint32_t j,
                                 double pi_rho2, double r) {
  double f = central_pair_force_any(m.cohesion, pi_rho2, p.p[j] / (p.rho[j] * p.rho[j]), m.s_ff, r, kernel_dw(r));
  if (m.cohesion.kind == CohesionKind::DensityDifference)  // its pair part (density_difference.cpp)
    f -= m.cohesion.strength * (p.coh_d[i] + p.coh_d[j]) *
         (cohesion_force_shape<CohesionKind::VdwPair>(m.cohesion, r, 0.0) - kernel_dw(r));
  return f;
}
}  // namespace

double virial_pressure(const Particles& p, const NeighborList& nl, const ForceModel& m,
                       const std::array<double, 3>& c, double r_virial) {
  if (r_virial <= 0.0) return 0.0;
  const std::size_t nf = p.n_fluid();
  const double rv2 = r_virial * r_virial;
  double sum = 0.0;
  for (std::size_t i = 0; i < nf; ++i) {
    const double pi_rho2 = p.p[i] / (p.rho[i] * p.rho[i]);
    for (std::uint64_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = nl.index[k];
      if (j <= i || j >= nf) continue;  // each fluid pair once
      double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      nl.box.nearest_image(dx, dy, dz);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= 1.0) continue;
      const double mx = p.x[i] - 0.5 * dx - c[0], my = p.y[i] - 0.5 * dy - c[1], mz = p.z[i] - 0.5 * dz - c[2];
      if (mx * mx + my * my + mz * mz >= rv2) continue;
      const double r = std::sqrt(r2);
      sum += r * central_pair_force(p, m, i, j, pi_rho2, r);  // r_ij · f_ij
    }
  }
  const double volume = 4.0 / 3.0 * std::numbers::pi * r_virial * r_virial * r_virial;
  return sum / (3.0 * volume);
}

double plane_normal_stress(const Particles& p, const NeighborList& nl, const ForceModel& m,
                           const std::array<double, 3>& c, double r_disk, int axis) {
  if (r_disk <= 0.0) return 0.0;
  const std::size_t nf = p.n_fluid();
  const double rd2 = r_disk * r_disk;
  const std::vector<double>* pos[3] = {&p.x, &p.y, &p.z};
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;  // the plane's own axes
  double sum = 0.0;
  for (std::size_t i = 0; i < nf; ++i) {
    const double ni = (*pos[axis])[i];
    if (ni < c[axis]) continue;  // i on the upper side, j on the lower: each crossing pair once
    const double pi_rho2 = p.p[i] / (p.rho[i] * p.rho[i]);
    for (std::uint64_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = nl.index[k];
      if (j >= nf) continue;
      double d[3] = {p.x[i] - p.x[j], p.y[i] - p.y[j], p.z[i] - p.z[j]};
      nl.box.nearest_image(d[0], d[1], d[2]);
      if (ni - d[axis] >= c[axis] || d[axis] <= 0.0) continue;  // j not on the lower side
      const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (r2 >= 1.0) continue;
      // Where the segment crosses the plane, relative to the disk's centre.
      const double t = (ni - c[axis]) / d[axis];
      const double u = (*pos[a1])[i] - t * d[a1] - c[a1], v = (*pos[a2])[i] - t * d[a2] - c[a2];
      if (u * u + v * v >= rd2) continue;
      const double r = std::sqrt(r2);
      sum += central_pair_force(p, m, i, j, pi_rho2, r) * d[axis] / r;  // the normal component of f_ij
    }
  }
  return sum / (std::numbers::pi * rd2);
}

void add_virial_profile(const Particles& p, const NeighborList& nl, const ForceModel& m, int axis, double lo,
                        double width, std::vector<VirialDiagonal>& bins) {
  const std::size_t nf = p.n_fluid();
  const std::vector<double>* pos[3] = {&p.x, &p.y, &p.z};
  for (std::size_t i = 0; i < nf; ++i) {
    const double pi_rho2 = p.p[i] / (p.rho[i] * p.rho[i]);
    for (std::uint64_t k = nl.begin(i); k < nl.end(i); ++k) {
      const std::uint32_t j = nl.index[k];
      if (j <= i || j >= nf) continue;  // each fluid pair once
      double d[3] = {p.x[i] - p.x[j], p.y[i] - p.y[j], p.z[i] - p.z[j]};
      nl.box.nearest_image(d[0], d[1], d[2]);
      const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (r2 >= 1.0) continue;
      const double b = std::floor(((*pos[axis])[i] - 0.5 * d[axis] - lo) / width);
      if (!(b >= 0.0 && b < static_cast<double>(bins.size()))) continue;  // outside, or NaN
      const double r = std::sqrt(r2), f = central_pair_force(p, m, i, j, pi_rho2, r) / r;
      VirialDiagonal& w = bins[static_cast<std::size_t>(b)];
      for (int a = 0; a < 3; ++a) w[a] += f * d[a] * d[a];
    }
  }
}

std::vector<double> unwrapped_x(const Particles& p, const Periodicity& box) {
  std::vector<double> xs(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(p.n_fluid()));
  if (box.periodic[0])
    for (std::size_t i = 0; i < xs.size(); ++i) xs[i] += p.image_x[i] * box.length[0];
  return xs;
}

double fluid_quantile(const Particles& p, const std::vector<double>& v, double q) {
  const std::size_t nf = p.n_fluid();
  if (nf == 0) return 0.0;
  std::vector<double> w(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(nf));
  const auto k = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(nf - 1));
  std::nth_element(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(k), w.end());
  return w[k];
}

namespace {
// The circle centred on the vertical axis r = 0 through the points (r, z):
// r² + z² = 2 z z_c + (R_c² − z_c²), linear least squares in z_c and C = R_c² − z_c².
struct AxisCircle {
  bool ok = false;
  double zc = 0.0, rc = 0.0;
};
AxisCircle axis_circle(const std::vector<std::array<double, 2>>& pts) {
  double s1 = 0, sz = 0, szz = 0, sq = 0, szq = 0;
  for (const auto& [r, z] : pts) {
    const double q = r * r + z * z;
    s1 += 1;
    sz += z;
    szz += z * z;
    sq += q;
    szq += z * q;
  }
  AxisCircle c;
  const double det = s1 * szz - sz * sz;
  if (pts.size() < 3 || !(det > 0.0)) return c;
  const double two_zc = (s1 * szq - sz * sq) / det;
  const double cc = (szz * sq - sz * szq) / det;
  c.zc = 0.5 * two_zc;
  c.rc = std::sqrt(std::max(0.0, cc + c.zc * c.zc));
  c.ok = c.rc > 0.0;
  return c;
}

// The angle inside the circle where it meets the wall z = wall, in degrees.
double contact_angle_of(const AxisCircle& c, double wall) {
  return std::acos(std::clamp((wall - c.zc) / c.rc, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}
}  // namespace

DropShape sessile_drop_shape(const Particles& p, const std::vector<double>& xs, double wall_surface, double spacing) {
  DropShape d;
  const std::size_t nf = p.n_fluid();
  if (nf == 0) return d;
  std::array<double, 3> c = fluid_centre_of_mass(p);
  c[0] = 0.0;
  for (std::size_t i = 0; i < nf; ++i) c[0] += xs[i];
  c[0] /= static_cast<double>(nf);
  d.axis[0] = c[0];
  d.axis[1] = c[1];
  const double half = 0.5 * spacing;
  double z_max = -1e300, z_min = 1e300;
  for (std::size_t i = 0; i < nf; ++i) {
    z_max = std::max(z_max, p.z[i]);
    z_min = std::min(z_min, p.z[i]);
    if (p.z[i] < wall_surface) ++d.below_wall;
  }
  d.height = z_max + half - wall_surface;
  // Hull in horizontal slabs one spacing thick, from the lowest fluid layer up: the outermost
  // radial distance from the axis in each slab (the paper's particle hull in vertical slices,
  // taken all around the axis).
  const int slabs = std::max(1, static_cast<int>(std::ceil((z_max - z_min) / spacing + 0.5)));
  std::vector<double> r_out(static_cast<std::size_t>(slabs), -1.0);
  for (std::size_t i = 0; i < nf; ++i) {
    const int k = std::clamp(static_cast<int>(std::floor((p.z[i] - z_min) / spacing + 0.5)), 0, slabs - 1);
    const double r = std::hypot(xs[i] - c[0], p.y[i] - c[1]);
    r_out[static_cast<std::size_t>(k)] = std::max(r_out[static_cast<std::size_t>(k)], r);
  }
  d.base_radius = r_out[0] + half;
  d.contact_angle_cap = 2.0 * std::atan2(d.height, d.base_radius) * 180.0 / std::numbers::pi;
  // Circle centred on the axis through the hull points (r, z): r² + z² = 2 z z_c + (R_c² − z_c²),
  // linear least squares in z_c and C = R_c² − z_c² (axis_circle above does the same for the
  // sides of a sliding drop; this one is kept as it was, whose bits the committed reports hold). The first slab (in the
  // wall's kernel range, where the hull is pulled by the wall) and the top slab (a cap of few particles) are left out;
  // the angle is where the circle meets the wall surface.
  double s1 = 0, sz = 0, szz = 0, sq = 0, szq = 0;
  int n = 0;
  for (int k = 1; k + 1 < slabs; ++k) {
    if (r_out[static_cast<std::size_t>(k)] < 0.0) continue;
    const double r = r_out[static_cast<std::size_t>(k)] + half;
    const double z = z_min + k * spacing;
    const double q = r * r + z * z;
    s1 += 1;
    sz += z;
    szz += z * z;
    sq += q;
    szq += z * q;
    ++n;
  }
  d.fit_points = n;
  d.contact_angle_fit = std::numeric_limits<double>::quiet_NaN();  // a puddle of few layers has no hull to fit
  const double det = s1 * szz - sz * sz;
  if (n >= 3 && det > 0.0) {
    const double two_zc = (s1 * szq - sz * sq) / det;
    const double cc = (szz * sq - sz * szq) / det;
    const double zc = 0.5 * two_zc;
    const double rc = std::sqrt(std::max(0.0, cc + zc * zc));
    if (rc > 0.0) {
      const double cosv = std::clamp((wall_surface - zc) / rc, -1.0, 1.0);
      d.contact_angle_fit = std::acos(cosv) * 180.0 / std::numbers::pi;
      double ss = 0.0;
      for (int k = 1; k + 1 < slabs; ++k) {
        if (r_out[static_cast<std::size_t>(k)] < 0.0) continue;
        const double r = r_out[static_cast<std::size_t>(k)] + half, z = z_min + k * spacing;
        const double e = std::hypot(r, z - zc) - rc;
        ss += e * e;
      }
      d.fit_rms = std::sqrt(ss / n);
    }
  }
  return d;
}

EdgeAngles sliding_drop_edge_angles(const Particles& p, const std::vector<double>& xs, double wall_surface,
                                    double spacing, double reach) {
  EdgeAngles e;
  e.front = e.rear = std::numeric_limits<double>::quiet_NaN();
  const std::size_t nf = p.n_fluid();
  if (nf == 0) return e;
  double cx = 0.0;
  for (std::size_t i = 0; i < nf; ++i) cx += xs[i] / static_cast<double>(nf);
  auto in_reach = [&](std::size_t i) { return std::abs(xs[i] - cx) <= reach; };
  double z_min = 1e300, z_max = -1e300;
  for (std::size_t i = 0; i < nf; ++i)
    if (in_reach(i)) {
      z_min = std::min(z_min, p.z[i]);
      z_max = std::max(z_max, p.z[i]);
    }
  if (z_max < z_min) return e;
  // The axis through the apex: first the mean x of the fluid in the top 0.75 spacings.
  double apex = 0.0, n_top = 0.0;
  for (std::size_t i = 0; i < nf; ++i)
    if (in_reach(i) && p.z[i] > z_max - 0.75 * spacing) {
      apex += xs[i];
      n_top += 1.0;
    }
  apex /= n_top;
  const int slabs = std::max(1, static_cast<int>(std::ceil((z_max - z_min) / spacing + 0.5)));
  std::vector<double> fore(static_cast<std::size_t>(slabs), -1e300), aft(static_cast<std::size_t>(slabs), 1e300);
  for (std::size_t i = 0; i < nf; ++i) {
    if (!in_reach(i)) continue;
    const auto k = static_cast<std::size_t>(
        std::clamp(static_cast<int>(std::floor((p.z[i] - z_min) / spacing + 0.5)), 0, slabs - 1));
    fore[k] = std::max(fore[k], xs[i]);
    aft[k] = std::min(aft[k], xs[i]);
  }
  // Each side's edge points as distances from an axis at x = a (centres lie half a spacing inside
  // the surface), as the sessile hull's, leaving out the lowest and the top slab.
  const double half = 0.5 * spacing;
  auto sides = [&](double a) {
    std::array<std::vector<std::array<double, 2>>, 2> pts;
    for (int k = 1; k + 1 < slabs; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (fore[kk] < -1e299) continue;
      const double z = z_min + k * spacing;
      pts[0].push_back({fore[kk] + half - a, z});
      pts[1].push_back({a - aft[kk] + half, z});
    }
    return pts;
  };
  // A smooth top: the axis where both sides' circles reach the same height (z_c + R_c), found by
  // bisection within a spacing of the top layer's mean x; the top layer's mean x if there is
  // no such point.
  auto top_gap = [&](double a) {
    const auto pts = sides(a);
    const AxisCircle f = axis_circle(pts[0]), r = axis_circle(pts[1]);
    return f.ok && r.ok ? (f.zc + f.rc) - (r.zc + r.rc) : std::numeric_limits<double>::quiet_NaN();
  };
  double lo = apex - spacing, hi = apex + spacing, g_lo = top_gap(lo), g_hi = top_gap(hi);
  if (std::isfinite(g_lo) && std::isfinite(g_hi) && g_lo * g_hi < 0.0) {
    for (int it = 0; it < 40; ++it) {
      const double mid = 0.5 * (lo + hi), g = top_gap(mid);
      if (!std::isfinite(g)) break;
      if ((g < 0.0) == (g_lo < 0.0)) {
        lo = mid;
        g_lo = g;
      } else {
        hi = mid;
      }
    }
    apex = 0.5 * (lo + hi);
  }
  const auto pts = sides(apex);
  e.front_points = static_cast<int>(pts[0].size());
  e.rear_points = static_cast<int>(pts[1].size());
  if (const AxisCircle c = axis_circle(pts[0]); c.ok) e.front = contact_angle_of(c, wall_surface);
  if (const AxisCircle c = axis_circle(pts[1]); c.ok) e.rear = contact_angle_of(c, wall_surface);
  return e;
}

DensityRange fluid_density_range(const Particles& p) {
  DensityRange r;
  if (p.n_fluid() == 0) return r;
  r.min = r.max = p.rho[0];
  for (std::size_t i = 1; i < p.n_fluid(); ++i) {
    r.min = std::min(r.min, p.rho[i]);
    r.max = std::max(r.max, p.rho[i]);
  }
  return r;
}

}  // namespace fracsph::solver

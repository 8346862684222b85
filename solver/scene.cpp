#include "solver/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "solver/diagnostics.hpp"
#include "solver/far_attraction.hpp"

namespace fracsph::solver {

std::vector<ParamDecl> common_parameters() {
  using D = ParamDecl;
  return {
      D::integer("threads", 1, 1, 256, "threads inside the run; results are bit-identical for any count"),
      D::real("cfl", 0.25, 0.01, 2.0, "factor C of the time step (physics.md: Time step)"),
      D::real("time_step.fixed", 0.0, 0.0, 100.0, "fixed time step; 0 = adaptive"),
      D::real("time_step.floor", 1e-5, 1e-12, 1.0, "a time step below this is a collapse: unstable"),
      D::real("fluid.s_ff", 0.05, 0.0, 1.0,
              "fluid-fluid strength s_ff of the pairwise force, eq. (3) (not used by the long_range cohesion)"),
      D::choice("fluid.cohesion", "long_range",
                {"long_range", "pairwise_spline", "vdw_pair", "kernel_difference", "density_difference"},
                "cohesion model (solver/cohesion.hpp, docs/liquid-model.md): long_range = a smooth attraction of range "
                "fluid.far_range (a liquid; the default from physics version 3), its bulk held by the many-body "
                "repulsion fluid.far_repulsion from version 5; pairwise_spline = the two-spline force "
                "of eq. (3) (physics versions 1-2: a soft solid); vdw_pair, kernel_difference and density_difference "
                "are measured candidates (none flows)"),
      D::real("fluid.cohesion_strength", 0.01, 0.0, 10.0,
              "kernel_difference: K of phi = -(s/s_ref) K (psi - W); density_difference: kappa"),
      D::real("fluid.far_attraction", 0.0079282, 0.0, 10.0,
              "long_range: K of the attraction phi = -w K psi_H / m between particles of mass m (poly6 kernel of "
              "support fluid.far_range); sets the surface tension: 0.0079282 gives 0.2482 on planar films at 20 "
              "particles per h^3 with the linear EOS (physics version 11; the paper's sigma 0.25); at 39.2 (m = 1, "
              "versions 7-10) sigma = 113.7 K, "
              "0.0022 for 0.2505; 0.00097 in versions 5-6, sigma 0.110; 0.0011 in versions 3-4"),
      D::real("fluid.far_range", 2.0, 0.5, 3.0,
              "long_range: support H of the attraction (h); periodic axes must be at least 3 (H + skin)"),
      D::real("fluid.far_repulsion", 10.0, 0.0, 50.0,
              "long_range: exponent gamma of a many-body repulsion on the attraction's kernel, e'(n~) = (K/2) "
              "(n~/n_ref)^gamma, that carries the attraction's bulk pressure instead of the SPH pressure "
              "(docs/liquid-model.md; the default from physics version 5; 0 = off, the liquid of versions 3-4)"),
      D::real("fluid.far_repulsion_wall_weight", 1.0, 0.0, 10.0,
              "long_range: weight of wall particles in the smoothed density of fluid.far_repulsion (0 = walls not "
              "counted: fluid next to a wall is as at a free surface)"),
      D::real("fluid.far_repulsion_density", 0.0, 0.0, 60.0,
              "long_range: n_ref of fluid.far_repulsion, the smoothed (mass) density at which the bulk is "
              "pressure-free; 0 = the equation of state's zero-pressure density"),
      D::real("fluid.far_wall_weight", -1.0, -1.0, 10.0,
              "long_range: weight w of wall particles in the attraction; -1 = from s_fs by fluid.far_wall_s_ref, "
              "fluid.far_wall_s_knee and fluid.far_wall_knee_slope (follows "
              "the s_fs ramp)"),
      D::real("fluid.far_wall_s_ref", 0.0575, 1e-4, 1.0,
              "long_range: up to fluid.far_wall_s_knee the wall weight is w = s_fs / this (w = 1 at it on that "
              "line); calibrated so that the static angles follow the paper's Fig. 4 (docs/liquid-model.md)"),
      D::real("fluid.far_wall_s_knee", 0.04, 0.0, 1.0,
              "long_range: the s_fs above which w grows at fluid.far_wall_knee_slope of 1 / fluid.far_wall_s_ref "
              "(from physics version 10)"),
      D::real("fluid.far_wall_knee_slope", 0.43, 0.0, 10.0,
              "long_range: w's slope above fluid.far_wall_s_knee as a fraction of its slope below; 0.43 puts the "
              "static angle at s_fs 0.05 near the paper's 25 deg (docs/liquid-model.md, version 10; 1 = the line "
              "of versions 5-9, up to rounding above the knee)"),
      D::real("fluid.wall_core", 0.01, 0.0, 100.0,
              "long_range: D0 of a short-range wall core (Monaghan 1994's Lennard-Jones boundary force, "
              "solver/wall_core.hpp) of strength D0 (w - w_c) for walls of weight w (fluid.far_wall_s_ref, "
              "fluid.far_wall_s_knee) above fluid.wall_core_onset, which otherwise draw fluid into the wall's top "
              "layer (from physics version 9; 0 = off)"),
      D::real("fluid.wall_core_range", 1.0, 0.25, 3.0, "long_range: range r0 of fluid.wall_core, in lattice spacings"),
      D::real("fluid.wall_core_onset", 0.87, 0.0, 10.0,
              "long_range: the wall weight w_c above which fluid.wall_core acts, D = D0 (w - w_c); 0.87 lies above "
              "every wall of the paper's range (s_fs <= 0.05: w <= 0.77 from physics version 10, 0.8696 before)"),
      D::choice("fluid.attraction_kernel", "poly6", {"poly6", "wendland_c2", "quartic2"},
                "vdw_pair: kernel psi of the attraction (wider kernels give a larger surface tension)"),
      D::real("fluid.viscosity", 0.03, 1e-6, 1e4, "dynamic viscosity mu, eq. (2)"),
      D::real("fluid.viscosity_epsilon2", 1e-3, 1e-8, 1.0, "epsilon^2 of the Morris viscous term"),
      D::real("fluid.density", 39.2, 10.0, 49.0,
              "liquid mass density rho0 (the paper's 39.2; the linear equation of state's zero-pressure density): "
              "with fluid.number_density it sets the particle mass m = rho0 / n"),
      D::real("fluid.number_density", 20.0, 10.0, 49.0,
              "particles per h^3, n: sets the lattice spacing n^(-1/3) and the particle mass m = fluid.density / n "
              "(physics version 11: 20; 39.2 = m 1 before, docs/liquid-model.md, \"Physics version 11\")"),
      D::choice("fluid.eos", "linear", {"van_der_waals", "linear", "van_der_waals_printed"},
                "equation of state, eq. (5): linear (cut at fluid.density, c0 = fluid.sound_speed; the default from "
                "physics version 11, whose shear wave at the paper's mu decays 25% fast with the vdW branch), "
                "calibrated vdW (the default up to version 10), or exactly as printed (singular)"),
      D::real("fluid.sound_speed", 1.0, 0.01, 100.0, "c0 of the linear equation of state"),
      D::real("neighbors.skin", 0.2, 0.02, 1.0, "Verlet skin added to the support h"),
      D::real("stop.end_time", 400.0, 0.0, 1e8, "simulated time at which the run stops"),
      D::integer("stop.max_steps", 1e9, 1, 1e12, "step count at which the run stops"),
      D::real("relax.time", 100.0, 0.0, 1e8, "set-up phase with velocity damping"),
      D::real("relax.damping", 0.1, 0.0, 10.0, "damping rate lambda_d during set-up: v <- v(1 - lambda_d dt)"),
      D::integer("output.sample_every", 20, 1, 1e9, "steps between time-series samples"),
      D::integer("snapshots.every", 0, 0, 1e9, "steps between ParaView snapshots; 0 = none"),
  };
}

const Scene* find_scene(const std::string& name) {
  for (const Scene* s : scene_registry())
    if (s->name() == name) return s;
  return nullptr;
}

void require_periodic_length(const Params& prm, const std::string& key, double length) {
  const bool long_range = prm.choice("fluid.cohesion") == "long_range" && prm.real("fluid.far_attraction") > 0.0;
  const double range = std::max(kernel_support, long_range ? prm.real("fluid.far_range") : 0.0);
  const double least = 2.0 * (range + prm.real("neighbors.skin"));
  if (length >= least) return;
  std::ostringstream m;
  m << "'" << key << "' gives a periodic length of " << length << " h, shorter than 2 (range + neighbors.skin) = "
    << least << " h" << (long_range ? " (range = fluid.far_range of the long_range cohesion)" : " (range = h)");
  throw InvalidParameters({ParamError{key, m.str()}});
}

void set_wall_weight_map(const Params& prm, FarAttraction& a) {
  a.fixed_wall_weight = prm.real("fluid.far_wall_weight");
  a.s_fs_ref = prm.real("fluid.far_wall_s_ref");
  a.s_fs_knee = prm.real("fluid.far_wall_s_knee");
  a.knee_slope = prm.real("fluid.far_wall_knee_slope");
}

double wall_attraction_ratio(const Params& prm, double s_fs) {
  if (prm.choice("fluid.cohesion") == "long_range") {
    FarAttraction a;
    set_wall_weight_map(prm, a);
    return a.weight_at(s_fs);
  }
  return prm.real("fluid.s_ff") > 0.0 ? s_fs / prm.real("fluid.s_ff") : 0.0;
}

double scene_wall_core_strength(const Params& prm) {
  if (!prm.has("wall.s_fs") || prm.choice("fluid.cohesion") != "long_range" || prm.real("fluid.far_attraction") <= 0.0)
    return 0.0;
  return wall_core_strength(prm.real("fluid.wall_core"), wall_attraction_ratio(prm, prm.real("wall.s_fs")),
                            prm.real("fluid.wall_core_onset"));
}

bool wall_core_acts(const Params& prm) { return scene_wall_core_strength(prm) > 0.0; }

std::vector<ParamError> check_common_params(const Params& prm) {
  std::vector<ParamError> errors;
  const double spacing = lattice_spacing(prm);
  if (const double r0 = prm.real("fluid.wall_core_range") * spacing; r0 >= kernel_support) {
    std::ostringstream m;
    m << "'fluid.wall_core_range' " << prm.real("fluid.wall_core_range") << " spacings is " << r0
      << " h, not below the kernel's support h = " << kernel_support
      << " (the core's force is evaluated on the within-h lists); give at most "
      << std::floor(kernel_support / spacing * 100.0) / 100.0 << " at fluid.number_density "
      << prm.real("fluid.number_density");
    errors.push_back({"fluid.wall_core_range", m.str()});
  }
  // A particle mass other than 1 rescales the pair strengths of the long_range attraction only
  // (configure_model): the history's pair forces (eq. 3 and the candidates) are defined per
  // particle pair at m = 1, so they run only as plain SPH (no strength) at another mass.
  if (const std::string kind = prm.choice("fluid.cohesion"); kind != "long_range" && particle_mass(prm) != 1.0) {
    const bool walls_pull = prm.has("wall.s_fs") && prm.real("wall.s_fs") > 0.0;
    if (kind != "pairwise_spline" || prm.real("fluid.s_ff") > 0.0 || walls_pull) {
      std::ostringstream m;
      m << "'fluid.cohesion' " << kind << " is defined for particle mass 1 only (fluid.number_density equal to "
        << "fluid.density; here " << prm.real("fluid.number_density") << " and " << prm.real("fluid.density")
        << "); at another mass use long_range, or pairwise_spline as plain SPH (fluid.s_ff 0"
        << (prm.has("wall.s_fs") ? ", wall.s_fs 0" : "") << ")";
      errors.push_back({"fluid.cohesion", m.str()});
    }
  }
  return errors;
}

double lattice_spacing(const Params& prm) { return std::cbrt(1.0 / prm.real("fluid.number_density")); }

double particle_mass(const Params& prm) { return prm.real("fluid.density") / prm.real("fluid.number_density"); }

double liquid_virial_pressure(const SimulationState& s, const std::array<double, 3>& c, double r_virial) {
  return s.model.particle_mass *
         (virial_pressure(s.particles, s.neighbors, s.model, c, r_virial) +
          far_attraction_virial(s.particles, s.far_neighbors, s.far_attraction, c.data(), r_virial));
}

double liquid_plane_normal_stress(const SimulationState& s, const std::array<double, 3>& c, double r_disk, int axis) {
  return s.model.particle_mass *
         (plane_normal_stress(s.particles, s.neighbors, s.model, c, r_disk, axis) +
          far_attraction_plane_stress(s.particles, s.far_neighbors, s.far_attraction, c.data(), r_disk, axis));
}

void add_liquid_virial_profile(const SimulationState& s, int axis, double lo, double width,
                               std::vector<std::array<double, 3>>& bins) {
  add_virial_profile(s.particles, s.neighbors, s.model, axis, lo, width, bins);
  add_far_attraction_virial_profile(s.particles, s.far_neighbors, s.far_attraction, axis, lo, width, bins);
}

void add_lattice_sphere(Particles& p, double radius, double spacing, const double c[3]) {
  const long n = static_cast<long>(std::ceil(radius / spacing)) + 1;
  for (long i = -n; i <= n; ++i)
    for (long j = -n; j <= n; ++j)
      for (long k = -n; k <= n; ++k) {
        const double x = i * spacing, y = j * spacing, z = k * spacing;
        if (x * x + y * y + z * z <= radius * radius) p.add(ParticleKind::Fluid, c[0] + x, c[1] + y, c[2] + z);
      }
}

double window_mean(const TimeSeries& series, const std::string& col, double t0, double t1) {
  const int c = series.column(col), t = series.column("time");
  if (c < 0 || t < 0) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& row : series.rows) {
    const double tt = row[static_cast<std::size_t>(t)], v = row[static_cast<std::size_t>(c)];
    if (tt >= t0 && tt <= t1 && std::isfinite(v)) {
      sum += v;
      ++n;
    }
  }
  return n ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

WindowStats window_stats(const TimeSeries& series, const std::string& col, double t_from) {
  WindowStats w;
  const int c = series.column(col), t = series.column("time");
  if (c < 0 || t < 0) return w;
  std::vector<double> v;
  for (const auto& row : series.rows)
    if (row[static_cast<std::size_t>(t)] >= t_from && std::isfinite(row[static_cast<std::size_t>(c)]))
      v.push_back(row[static_cast<std::size_t>(c)]);
  w.count = v.size();
  if (v.empty()) {
    w.mean = std::numeric_limits<double>::quiet_NaN();
    return w;
  }
  double sum = 0.0;
  for (double x : v) sum += x;
  w.mean = sum / static_cast<double>(v.size());
  const std::size_t blocks = 5;
  if (v.size() < 2 * blocks) return w;
  const std::size_t per = v.size() / blocks;
  double ss = 0.0;
  for (std::size_t b = 0; b < blocks; ++b) {
    double m = 0.0;
    for (std::size_t k = 0; k < per; ++k) m += v[b * per + k];
    m /= static_cast<double>(per);
    ss += (m - w.mean) * (m - w.mean);
  }
  w.stderr_ = std::sqrt(ss / static_cast<double>(blocks - 1) / static_cast<double>(blocks));
  return w;
}

double Scene::energy_conserved_from(const Params& prm) const { return prm.real("relax.time"); }

double Scene::nonaffine_window_from(const Params& prm) const {
  const double t = energy_conserved_from(prm);
  return std::isfinite(t) ? t : prm.real("relax.time");
}

}  // namespace fracsph::solver

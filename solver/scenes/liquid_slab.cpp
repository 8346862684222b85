// Scene liquid_slab: a planar film of liquid, periodic in x and y, with a free surface above and
// below (no walls, no gravity): the model's surface tension without curvature, radius or a choice
// of where a drop's interior begins. By the route of Kirkwood and Buff (1949), the film's two
// surfaces carry σ = ∫ (p_N − p_T) dz / 2 over the film, which with the whole film's virial W_aa
// (add_virial_profile, diagnostics.hpp) plus its kinetic part Σ m v_a² is
// σ = (W_zz − (W_xx + W_yy)/2) / (2A), A = L² (the cell as built, in whole lattice spacings).
// In mechanical equilibrium p_N vanishes across the film (nothing outside it pushes), and in its
// core, deeper than the surface zone, the liquid is an isotropic bulk at zero pressure: both are
// reported (their static parts; the kinetic part of a film at rest is below 1e-6), as the checks
// that the film is at rest and thick enough.
// Why it exists: eq. (6) on a drop (zero_gravity_droplet) takes P₀ over a sphere of radius R − h,
// which with the long_range cohesion (range H = 2 h) still holds the surface zone's tangential
// stress; this film measures σ without that choice (docs/liquid-model.md, "Surface tension").
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "solver/diagnostics.hpp"
#include "solver/far_attraction.hpp"
#include "solver/scene.hpp"

namespace fracsph::solver {
namespace {

class LiquidSlab final : public Scene {
 public:
  std::string name() const override { return "liquid_slab"; }
  std::string summary() const override {
    return "planar liquid film with two free surfaces: surface tension by Kirkwood-Buff (no curvature, no radius)";
  }

  std::vector<ParamDecl> parameters() const override {
    using D = ParamDecl;
    return {
        D::real("box_h", 4.8, 2.4, 40.0,
                "edge of the square periodic cell in x and y (h), at least 2 (range + skin): 4.4 h with the "
                "long_range cohesion's H = 2 h"),
        D::real("film_h", 9.0, 2.0, 60.0, "initial thickness of the film (h), in whole lattice layers"),
        D::real("initial.jitter", 0.2, 0.0, 0.45,
                "random displacement of each lattice site, per axis, uniform in +-jitter spacings (seeded hash): the "
                "simple-cubic lattice is metastable, and a film started from it disorders after the set-up"),
        D::integer("initial.seed", 1, 0, 1e9, "seed of the jitter"),
        D::real("relax.time", 100.0, 0.0, 1e8, "set-up phase with velocity damping"),
        D::real("stop.end_time", 300.0, 0.0, 1e8, "simulated time at which the run stops"),
        D::real("measure.window", 0.5, 0.05, 1.0,
                "fraction of the time after set-up, at the end, over which the results are averaged"),
        D::real("measure.core_depth", 3.0, 0.0, 30.0,
                "the film's core lies deeper than this below each surface (h): beyond the surface zone, "
                "H + h with the long_range cohesion"),
    };
  }

  // The film must have a core: at least 2 measure.core_depth + h thick as built (whole layers).
  std::vector<ParamError> check(const Params& prm) const override {
    const double dx = lattice_spacing(prm), depth = prm.real("measure.core_depth");
    const double thickness = static_cast<double>(std::max(2L, std::lround(prm.real("film_h") / dx))) * dx;
    if (thickness >= 2.0 * depth + 1.0) return {};
    std::ostringstream m;
    m << "'film_h' builds a film " << thickness
      << " h thick, which has no core deeper than measure.core_depth = " << depth
      << " h below both surfaces: it must be at least 2 measure.core_depth + 1 h = " << 2.0 * depth + 1.0
      << " h thick in whole lattice layers, so give film_h = " << std::ceil((2.0 * depth + 1.0) / dx) * dx
      << " or more, or a smaller measure.core_depth";
    return {ParamError{"film_h", m.str()}};
  }

  void build(const Params& prm, SimulationState& s) const override {
    const double dx = s.time_step.spacing;
    const long n = std::max(4L, std::lround(prm.real("box_h") / dx));
    const long layers = std::max(2L, std::lround(prm.real("film_h") / dx));
    const double length = static_cast<double>(n) * dx, thickness = static_cast<double>(layers) * dx;
    require_periodic_length(prm, "box_h", length);
    for (int d = 0; d < 2; ++d) s.neighbors.box.set(d, 0.0, length);
    const double jitter = prm.real("initial.jitter") * dx;
    const auto seed = static_cast<std::uint64_t>(prm.integer("initial.seed"));
    std::uint64_t site = 0;
    const auto at = [&](long i, int axis) {
      return (static_cast<double>(i) + 0.5) * dx + jitter * lattice_jitter(seed, site, axis);
    };
    for (long k = 0; k < layers; ++k)
      for (long i = 0; i < n; ++i)
        for (long j = 0; j < n; ++j, ++site)
          s.particles.add(ParticleKind::Fluid, s.neighbors.box.wrap(0, at(i, 0)), s.neighbors.box.wrap(1, at(j, 1)),
                          at(k, 2) - 0.5 * thickness);
    // A particle far from the film has been ejected: an instability of the run.
    s.domain.lo[2] = -thickness - 4.0;
    s.domain.hi[2] = thickness + 4.0;
    s.scene_state["length"] = length;
    s.scene_state["film_thickness_built"] = thickness;
  }

  void update_schedules(const Params& prm, SimulationState& s) const override {
    s.damping = s.time < prm.real("relax.time") ? prm.real("relax.damping") : 0.0;
  }

  std::vector<std::string> sample_columns() const override {
    return {"surface_tension", "pressure_normal_core", "pressure_tangential_core", "core_density", "film_thickness"};
  }

  void sample(const Params& prm, const SimulationState& s, std::vector<double>& row) const override {
    const Film f = film_of(prm, s);
    row.push_back(f.surface_tension);
    row.push_back(f.p_normal_core);
    row.push_back(f.p_tangential_core);
    row.push_back(f.core_density);
    row.push_back(f.thickness);
  }

  void finish(const Params& prm, const SimulationState& s, RunResult& out) const override {
    const double relax = prm.real("relax.time");
    const double t_from = s.time - prm.real("measure.window") * std::max(0.0, s.time - relax);
    for (const char* col :
         {"surface_tension", "pressure_normal_core", "pressure_tangential_core", "core_density", "film_thickness"}) {
      const WindowStats w = window_stats(s.series, col, t_from);
      out.scalars[col] = w.mean;
      out.scalars[std::string(col) + "_stderr"] = w.stderr_;
    }
    out.scalars["measure_from_time"] = t_from;
    out.scalars["film_thickness_built"] = s.scene_state.at("film_thickness_built");
    out.scalars["cell_length"] = s.scene_state.at("length");
    out.texts["surface_tension_method"] =
        "Kirkwood-Buff: sigma = (W_zz - (W_xx + W_yy)/2) / (2 A) from the static virial W_aa of every fluid pair "
        "(pressure, pair and far-attraction forces) plus the kinetic part sum m v_a^2 (m the particle mass), A = "
        "cell_length^2 (box_h in "
        "whole lattice spacings); window means after set-up. pressure_*_core: W_zz and (W_xx + W_yy)/2 (static) of "
        "the pairs with midpoints deeper than measure.core_depth below both equimolar surfaces (the film's mean z +- "
        "N / (2 fluid.number_density A)), over that volume (0 in a film at rest). film_thickness = N m / (core_density "
        "A), "
        "m the particle mass";
  }

 private:
  struct Film {
    double surface_tension = std::numeric_limits<double>::quiet_NaN();
    double p_normal_core = std::numeric_limits<double>::quiet_NaN();
    double p_tangential_core = std::numeric_limits<double>::quiet_NaN();
    double core_density = std::numeric_limits<double>::quiet_NaN();
    double thickness = std::numeric_limits<double>::quiet_NaN();
  };

  static Film film_of(const Params& prm, const SimulationState& s) {
    const Particles& p = s.particles;
    const std::size_t nf = p.n_fluid();
    Film f;
    if (nf == 0) return f;
    // The film's extent in z, and its mid-plane.
    double zmin = p.z[0], zmax = p.z[0], mid = 0.0;
    for (std::size_t i = 0; i < nf; ++i) {
      zmin = std::min(zmin, p.z[i]);
      zmax = std::max(zmax, p.z[i]);
      mid += p.z[i] / static_cast<double>(nf);
    }
    const double length = s.scene_state.at("length"), area = length * length;
    // The core: pair midpoints deeper than measure.core_depth below both equimolar surfaces, placed
    // at the bulk density from the mid-plane (so that no single outlying particle moves them).
    const double half = 0.5 * static_cast<double>(nf) / (prm.real("fluid.number_density") * area);
    const double m = s.model.particle_mass;  // the virial sums are per unit particle mass
    const double depth = prm.real("measure.core_depth"), core_lo = mid - half + depth, core_hi = mid + half - depth;
    if (core_hi > core_lo) {
      std::vector<VirialDiagonal> core(1, VirialDiagonal{});
      add_liquid_virial_profile(s, 2, core_lo, core_hi - core_lo, core);
      const double volume = (core_hi - core_lo) * area;
      f.p_normal_core = m * core[0][2] / volume;
      f.p_tangential_core = m * 0.5 * (core[0][0] + core[0][1]) / volume;
      std::size_t in_core = 0;
      double rho = 0.0;
      for (std::size_t i = 0; i < nf; ++i)
        if (p.z[i] >= core_lo && p.z[i] < core_hi) {
          ++in_core;
          rho += p.rho[i];
        }
      if (in_core > 0) {
        const double n_core = rho / static_cast<double>(in_core);  // particles per h³
        f.core_density = m * n_core;
        f.thickness = static_cast<double>(nf) / (n_core * area);
      }
    }
    // Every pair: one bin reaching past the film on both sides.
    const double lo = zmin - 4.0, span = zmax - zmin + 8.0;
    std::vector<VirialDiagonal> all(1, VirialDiagonal{});
    add_liquid_virial_profile(s, 2, lo, span, all);
    // The kinetic part Σ v_a² (per unit particle mass, as the static part): nothing at rest, and
    // isotropic motion cancels.
    for (std::size_t i = 0; i < nf; ++i) {
      all[0][0] += p.vx[i] * p.vx[i];
      all[0][1] += p.vy[i] * p.vy[i];
      all[0][2] += p.vz[i] * p.vz[i];
    }
    f.surface_tension = m * (all[0][2] - 0.5 * (all[0][0] + all[0][1])) / (2.0 * area);
    return f;
  }
};

}  // namespace

const Scene& liquid_slab_scene() {
  static const LiquidSlab scene;
  return scene;
}

}  // namespace fracsph::solver

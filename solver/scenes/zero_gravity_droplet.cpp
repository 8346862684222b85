// Scene zero_gravity_droplet (paper Sec. III, Fig. 2): a sphere of radius R cut from the
// liquid lattice, no walls, no gravity, relaxed with set-up damping, then measured undamped.
// Surface tension from Young–Laplace, σ = R P₀ / 2 (eq. 6), with the virial pressure P₀ (eq. 7).
#include <cmath>
#include <limits>

#include "solver/diagnostics.hpp"
#include "solver/integrator.hpp"
#include "solver/scene.hpp"

namespace fracsph::solver {
namespace {

class ZeroGravityDroplet final : public Scene {
 public:
  std::string name() const override { return "zero_gravity_droplet"; }
  std::string summary() const override {
    return "droplet in zero gravity: surface tension from the virial pressure (Young-Laplace)";
  }

  std::vector<ParamDecl> parameters() const override {
    using D = ParamDecl;
    return {
        D::real("droplet_radius_h", 3.0, 0.5, 20.0, "initial drop radius in units of the support h"),
        D::real("relax.time", 100.0, 0.0, 1e8, "set-up phase with velocity damping"),
        D::real("stop.end_time", 400.0, 0.0, 1e8, "simulated time at which the run stops"),
        D::real("stop.equilibrium_kinetic_energy", 0.0, 0.0, 1.0,
                "stop once the kinetic energy per particle after set-up falls below this (0 = off)"),
        D::real("measure.virial_depth", 1.0, 0.0, 10.0,
                "P0 is summed over pairs with midpoint within R - depth of the centre (eq. 7: depth = h)"),
        D::real("measure.core_depth", 3.0, 0.0, 30.0,
                "P_core is summed over pairs with midpoint within R - core_depth: the drop's core, beyond the surface "
                "zone whose tangential stress the sphere of eq. (7) still holds (H + h with the long_range cohesion)"),
        D::real("measure.window", 0.5, 0.05, 1.0,
                "fraction of the time after set-up, at the end, over which P0, R and sigma are averaged"),
    };
  }

  void build(const Params& prm, SimulationState& s) const override {
    const double spacing = s.time_step.spacing;
    const double centre[3] = {0.0, 0.0, 0.0};
    const double radius = prm.real("droplet_radius_h");
    add_lattice_sphere(s.particles, radius, spacing, centre);
    // The drop cannot legitimately travel far in zero gravity: a particle 3R + 4h away from
    // the centre has been ejected, which is an instability of the run.
    const double reach = 3.0 * radius + 4.0;
    for (int d = 0; d < 3; ++d) {
      s.domain.lo[d] = -reach;
      s.domain.hi[d] = reach;
    }
    // No gravity, no walls: nothing else to build.
  }

  void update_schedules(const Params& prm, SimulationState& s) const override {
    s.damping = s.time < prm.real("relax.time") ? prm.real("relax.damping") : 0.0;
  }

  std::vector<std::string> sample_columns() const override {
    return {"virial_pressure", "droplet_radius", "interior_density", "surface_tension", "virial_pressure_core"};
  }

  void sample(const Params& prm, const SimulationState& s, std::vector<double>& row) const override {
    const auto c = fluid_centre_of_mass(s.particles);
    const DropSize size = drop_size(s.particles, c);
    const double rv = size.radius - prm.real("measure.virial_depth");
    const double p0 = liquid_virial_pressure(s, c, rv);
    row.push_back(p0);
    row.push_back(size.radius);
    row.push_back(s.model.particle_mass * size.interior_density);  // in mass units
    row.push_back(0.5 * size.radius * p0);  // eq. (6)
    // The core's pressure: NaN where the drop has no core (R − core_depth below h/2).
    const double rc = size.radius - prm.real("measure.core_depth");
    row.push_back(rc < 0.5 ? std::numeric_limits<double>::quiet_NaN() : liquid_virial_pressure(s, c, rc));
  }

  std::optional<std::string> stop_reason(const Params& prm, const SimulationState& s) const override {
    const double tol = prm.real("stop.equilibrium_kinetic_energy");
    if (tol <= 0.0 || s.time < prm.real("relax.time") || s.particles.n_fluid() == 0) return std::nullopt;
    const double ke = s.model.particle_mass * kinetic_energy(s.particles) / static_cast<double>(s.particles.n_fluid());
    if (ke < tol) return "equilibrium";
    return std::nullopt;
  }

  void finish(const Params& prm, const SimulationState& s, RunResult& out) const override {
    const double relax = prm.real("relax.time");
    const double t_from = s.time - prm.real("measure.window") * std::max(0.0, s.time - relax);
    const WindowStats p0 = window_stats(s.series, "virial_pressure", t_from);
    const WindowStats r = window_stats(s.series, "droplet_radius", t_from);
    const WindowStats rho = window_stats(s.series, "interior_density", t_from);
    const WindowStats sigma = window_stats(s.series, "surface_tension", t_from);
    out.scalars["virial_pressure"] = p0.mean;
    out.scalars["virial_pressure_stderr"] = p0.stderr_;
    out.scalars["droplet_radius"] = r.mean;
    out.scalars["mean_density"] = rho.mean;
    out.scalars["surface_tension"] = 0.5 * r.mean * p0.mean;  // eq. (6) on the window means
    out.scalars["surface_tension_stderr"] = sigma.stderr_;
    const WindowStats core = window_stats(s.series, "virial_pressure_core", t_from);
    if (core.count > 0) {
      out.scalars["virial_pressure_core"] = core.mean;
      out.scalars["virial_pressure_core_stderr"] = core.stderr_;
      out.scalars["surface_tension_core"] = 0.5 * r.mean * core.mean;
      out.scalars["surface_tension_core_stderr"] = 0.5 * r.mean * core.stderr_;
    }
    out.scalars["measure_from_time"] = t_from;
    out.scalars["measure_samples"] = static_cast<double>(p0.count);
    out.texts["surface_tension_method"] =
        "Young-Laplace sigma = R P0 / 2 (eq. 6); P0 virial pressure (eq. 7) over pairs with midpoint within "
        "R - measure.virial_depth (default h) of the centre of mass; R = (3 N m/(4 pi rho_interior))^(1/3) (m the "
        "particle mass); window means "
        "after set-up. "
        "surface_tension_core = R P_core / 2 with P_core over R - measure.core_depth (the core beyond the surface "
        "zone; "
        "absent when R - core_depth < h/2)";
  }
};

}  // namespace

const Scene& zero_gravity_droplet_scene() {
  static const ZeroGravityDroplet scene;
  return scene;
}

}  // namespace fracsph::solver

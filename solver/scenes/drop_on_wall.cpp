#include "solver/scenes/drop_on_wall.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/scene.hpp"

namespace fracsph::solver {

std::vector<ParamDecl> drop_on_wall_parameters() {
  using D = ParamDecl;
  return {
      D::real("droplet_radius_h", 2.0, 0.5, 20.0, "initial drop radius in h (gravity_mode by_g)"),
      D::real("bond", 0.5, 0.0, 20.0, "Bond number Bo = rho g V^(2/3) / sigma, eq. (8)"),
      D::choice("gravity_mode", "by_g", {"by_g", "by_radius"},
                "by_g: g from Bo at the given radius; by_radius: radius from Bo at the given g (paper Sec. IV)"),
      D::real("gravity", 1.139e-4, 1e-8, 1.0, "|g| for gravity_mode by_radius (the paper's 0.0001139)"),
      D::real("fluid.surface_tension", 0.246, 0.01, 10.0,
              "measured sigma used to turn Bo into g (zero-gravity drops of the long_range liquid: 0.229 at R = 3 h, 0.263 at "
              "R = 4 h; the pairwise force of eq. 3 at s_ff = 0.05: 0.21)"),
      D::real("wall.s_fs", 0.03, 0.0, 1.0, "fluid-solid strength s_fs: of the pairwise force, eq. (3), or (long_range) the wall weight "
                                               "s_fs / fluid.far_wall_s_ref"),
      D::integer("wall.layers", 5, 1, 40, "wall thickness in lattice layers (5 layers = 1.18 h >= support)"),
      D::real("wall.margin_h", 3.0, 0.0, 100.0, "footprint beyond the base radius the drop is expected to reach"),
      D::choice("wall.velocity_model", "zero", {"zero", "extrapolated"},
                "wall velocity in the viscous term: zero (no slip at the particles) or extrapolated (Adami 2012)"),
      D::real("ramp.s_fs_time", 100.0, 0.0, 1e6, "s_fs rises linearly from 0 over this time (damped)"),
      D::real("relax.time", 150.0, 0.0, 1e8, "set-up with damping: covers the s_fs ramp and settling"),
      D::real("ramp.gravity_time", 100.0, 0.0, 1e6, "gravity rises linearly over this time after set-up"),
  };
}

double drop_radius_for(const Params& prm) {
  if (prm.choice("gravity_mode") == "by_g") return prm.real("droplet_radius_h");
  const double v23 = prm.real("bond") * prm.real("fluid.surface_tension") / (prm.real("fluid.density") * prm.real("gravity"));
  return std::cbrt(3.0 / (4.0 * std::numbers::pi)) * std::sqrt(v23);
}

double gravity_for(const Params& prm, double volume) {
  if (prm.choice("gravity_mode") == "by_radius") return prm.real("gravity");
  return prm.real("bond") * prm.real("fluid.surface_tension") / (prm.real("fluid.density") * std::cbrt(volume * volume));
}

namespace {
// Base radius of a spherical cap of volume V at contact angle θ.
double cap_base_radius(double volume, double theta) {
  const double c = std::cos(theta);
  const double rc = std::cbrt(3.0 * volume / (std::numbers::pi * (1.0 - c) * (1.0 - c) * (2.0 + c)));
  return theta >= 0.5 * std::numbers::pi ? rc : rc * std::sin(theta);
}
}  // namespace

DropOnWall build_drop_on_wall(const Params& prm, SimulationState& s, double periodic_length_x) {
  DropOnWall d;
  const double spacing = s.time_step.spacing;
  d.radius = drop_radius_for(prm);
  d.bond = prm.real("bond");
  d.wall.spacing = spacing;
  d.wall.layers = static_cast<int>(prm.integer("wall.layers"));
  d.wall.z_top = 0.0;
  // The drop's lowest lattice layer one spacing above the wall's top layer.
  const double cz = spacing + std::floor(d.radius / spacing) * spacing;
  const double centre[3] = {0.0, 0.0, cz};
  add_lattice_sphere(s.particles, d.radius, spacing, centre);
  d.volume = static_cast<double>(s.particles.n_fluid()) / prm.real("fluid.density");
  d.gravity = gravity_for(prm, d.volume);

  // Footprint: as far as the drop can spread. Young–Dupré (physics.md), cos θ ≈ 2 w − 1 with w the
  // wall's attraction relative to the liquid's, less 20° (the long_range liquid spreads further
  // than Young–Dupré on wetting walls: 13° at w = 0.9, where it gives 37°) and no flatter than
  // 10°, gives the base radius; the margin covers the flattening by gravity.
  const double ratio = wall_attraction_ratio(prm, prm.real("wall.s_fs"));
  const double deg = std::numbers::pi / 180.0;
  const double theta = std::max(10.0 * deg, std::acos(std::clamp(2.0 * ratio - 1.0, -1.0, 1.0)) - 20.0 * deg);
  const double reach = std::max(cap_base_radius(d.volume, theta), d.radius) + prm.real("wall.margin_h");
  const double half_y = std::ceil(reach / spacing) * spacing;
  d.wall.y0 = -half_y;
  d.wall.y1 = half_y;
  if (periodic_length_x > 0.0) {
    const double len = std::ceil(periodic_length_x / spacing) * spacing;
    d.wall.x0 = -0.5 * len;
    d.wall.x1 = 0.5 * len;
    s.neighbors.box.set(0, d.wall.x0, len);
  } else {
    d.wall.x0 = -half_y;
    d.wall.x1 = half_y;
  }
  add_flat_wall(s.particles, d.wall);
  compute_wall_base_density(s.particles, s.neighbors.box, s.threads);

  // A fluid particle beyond the footprint edge has run off the wall or bounced far away.
  const double far = 4.0 * d.radius + 10.0;
  s.domain.lo[0] = periodic_length_x > 0.0 ? -1e300 : d.wall.x0 - 2.0;
  s.domain.hi[0] = periodic_length_x > 0.0 ? 1e300 : d.wall.x1 + 2.0;
  s.domain.lo[1] = d.wall.y0 - 2.0;
  s.domain.hi[1] = d.wall.y1 + 2.0;
  s.domain.lo[2] = d.wall.z_top - d.wall.layers * spacing;
  s.domain.hi[2] = cz + far;
  s.model.s_fs = 0.0;
  s.model.extrapolated_wall_velocity = prm.choice("wall.velocity_model") == "extrapolated";
  // What the schedules and diagnostics of both wall scenes read back (checkpointed with the state).
  s.scene_state["gravity"] = d.gravity;
  s.scene_state["wall_surface"] = d.wall.surface();
  s.scene_state["volume"] = d.volume;
  return d;
}

double drop_on_wall_settled_time(const Params& prm) { return prm.real("relax.time") + prm.real("ramp.gravity_time"); }

void drop_on_wall_schedule(const Params& prm, SimulationState& s, double gravity, const double direction[3]) {
  const double t = s.time;
  const double t_sfs = prm.real("ramp.s_fs_time");
  s.model.s_fs = prm.real("wall.s_fs") * (t_sfs > 0.0 ? std::min(1.0, t / t_sfs) : 1.0);
  const double relax = prm.real("relax.time");
  s.damping = t < relax ? prm.real("relax.damping") : 0.0;
  const double t_g = prm.real("ramp.gravity_time");
  const double ramp = t < relax ? 0.0 : (t_g > 0.0 ? std::min(1.0, (t - relax) / t_g) : 1.0);
  for (int k = 0; k < 3; ++k) s.model.gravity[k] = gravity * ramp * direction[k];
}

}  // namespace fracsph::solver

// Wall validation with analytic answers (physics.md, "Sliding drops"; Morris 1997):
//   poiseuille_channel: body-force-driven flow between two walls, u(z) = g/(2ν) z (H − z);
//   nusselt_film:       a liquid film on an inclined wall, mean speed ρ g sin α H²/(3μ).
// Both are periodic in x and y; the wall surface is half a spacing beyond the outer wall layer,
// so H is the distance between wall surfaces (channel) or from the wall surface to the fluid's
// top (film). They tell whether the wall or the resolution is to blame for the drop speeds.
#include <cmath>
#include <numbers>

#include "solver/scene.hpp"
#include "solver/walls.hpp"

namespace fracsph::solver {
namespace {

std::vector<ParamDecl> flow_parameters(double default_g, double default_end_time) {
  using D = ParamDecl;
  return {
      D::real("gap_h", 4.0, 1.5, 50.0, "channel: distance between the wall surfaces; film: film thickness (h)"),
      D::real("period_h", 4.8, 2.4, 100.0,
              "periodic lengths along x and y (h), at least 2 (range + skin): 2.4 h, or 4.4 h with the long_range "
              "cohesion's H = 2 h"),
      D::real("body_force", default_g, 0.0, 1.0,
              "driving acceleration g along x (film: |g|, tilted by inclination_deg)"),
      D::real("fluid.viscosity", 1.0, 1e-6, 1e4, "dynamic viscosity mu: high, so the flow develops quickly"),
      D::real("wall.s_fs", 0.05, 0.0, 1.0, "fluid-solid strength s_fs of eq. (3)"),
      D::integer("wall.layers", 4, 1, 40, "wall thickness in lattice layers (5 up to physics version 10)"),
      D::choice("wall.velocity_model", "zero", {"zero", "extrapolated"}, "wall velocity in the viscous term"),
      D::real("relax.time", 0.0, 0.0, 1e8, "set-up damping (none needed: the lattice fills the gap)"),
      D::real("stop.end_time", default_end_time, 0.0, 1e8,
              "simulated time: several viscous times, H^2/(pi^2 nu) for the channel, 4 H^2/(pi^2 nu) for the film "
              "(its slowest mode is a quarter wave: ~270 at mu = 1 and the default gap)"),
      D::real("measure.window", 0.25, 0.01, 1.0, "fraction of the run at its end over which the profile is averaged"),
      D::integer("measure.bins", 12, 3, 200, "velocity-profile bins across the gap"),
  };
}

class WallFlow : public Scene {
 public:
  explicit WallFlow(bool channel) : channel_(channel) {}
  std::string name() const override { return channel_ ? "poiseuille_channel" : "nusselt_film"; }
  std::string summary() const override {
    return channel_ ? "body-force Poiseuille flow between two walls: profile against the parabola, slip length"
                    : "liquid film on an inclined wall: mean speed against Nusselt's rho g sin(alpha) H^2 / (3 mu)";
  }
  std::vector<ParamDecl> parameters() const override {
    auto d = flow_parameters(2e-4, channel_ ? 400.0 : 1400.0);
    if (!channel_)
      d.push_back(ParamDecl::real("inclination_deg", 30.0, 0.0, 90.0, "wall inclination alpha from the horizontal"));
    return d;
  }

  void build(const Params& prm, SimulationState& s) const override {
    const double dx = s.time_step.spacing;
    const double period = std::ceil(prm.real("period_h") / dx) * dx;  // never below period_h
    require_periodic_length(prm, "period_h", period);
    // Fluid layers fill the gap: layer k at z = (k + ½) Δ above the bottom wall surface (z = 0).
    const long layers = std::max(1L, std::lround(prm.real("gap_h") / dx));
    const long n = std::lround(period / dx);
    for (long k = 0; k < layers; ++k)
      for (long i = 0; i < n; ++i)
        for (long j = 0; j < n; ++j)
          s.particles.add(ParticleKind::Fluid, (i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx);
    const double gap = static_cast<double>(layers) * dx;
    FlatWall bottom;
    bottom.x0 = bottom.y0 = 0.0;
    bottom.x1 = bottom.y1 = period;
    bottom.spacing = dx;
    bottom.layers = static_cast<int>(prm.integer("wall.layers"));
    bottom.z_top = -0.5 * dx;  // surface at z = 0
    add_flat_wall(s.particles, bottom);
    if (channel_) {
      // The top wall mirrors the bottom one: its lowest layer half a spacing above z = gap.
      FlatWall top = bottom;
      top.z_top = gap + 0.5 * dx + (top.layers - 1) * dx;
      add_flat_wall(s.particles, top);
    }
    s.neighbors.box.set(0, 0.0, period);
    s.neighbors.box.set(1, 0.0, period);
    compute_wall_base_density(s.particles, s.neighbors.box, s.threads);
    s.model.s_fs = prm.real("wall.s_fs");
    s.model.extrapolated_wall_velocity = prm.choice("wall.velocity_model") == "extrapolated";
    const double g = prm.real("body_force");
    if (channel_) {
      s.model.gravity[0] = g;
    } else {
      const double a = prm.real("inclination_deg") * std::numbers::pi / 180.0;
      s.model.gravity[0] = g * std::sin(a);
      s.model.gravity[2] = -g * std::cos(a);
    }
    s.domain.lo[2] = -2.0;
    s.domain.hi[2] = gap + (channel_ ? 2.0 : 20.0);
    s.scene_state["gap"] = gap;
  }

  void update_schedules(const Params& prm, SimulationState& s) const override {
    s.damping = s.time < prm.real("relax.time") ? prm.real("relax.damping") : 0.0;
  }

  std::vector<std::string> sample_columns() const override { return {"mean_velocity", "max_velocity", "film_top"}; }

  void sample(const Params&, const SimulationState& s, std::vector<double>& row) const override {
    const Particles& p = s.particles;
    double sum = 0.0, vmax = 0.0, top = 0.0;
    for (std::size_t i = 0; i < p.n_fluid(); ++i) {
      sum += p.vx[i];
      vmax = std::max(vmax, p.vx[i]);
      top = std::max(top, p.z[i]);
    }
    row.insert(row.end(), {p.n_fluid() ? sum / static_cast<double>(p.n_fluid()) : 0.0, vmax, top});
  }

  void finish(const Params& prm, const SimulationState& s, RunResult& out) const override {
    const Particles& p = s.particles;
    const double rho = prm.real("fluid.density"), mu = prm.real("fluid.viscosity"), nu = mu / rho;
    const double dx = s.time_step.spacing;
    // H: between wall surfaces (channel), or wall surface to the film's free surface (top
    // particle layer + Δ/2, averaged over the window).
    const double from = s.time - prm.real("measure.window") * s.time;
    const double gap = channel_ ? s.scene_state.at("gap") : window_stats(s.series, "film_top", from).mean + 0.5 * dx;
    const double g = s.model.gravity[0];
    const double u_mean_an = channel_ ? g * gap * gap / (12.0 * nu) : g * gap * gap / (3.0 * nu);
    const WindowStats mean = window_stats(s.series, "mean_velocity", from);
    out.scalars["gap"] = gap;
    out.scalars["mean_velocity"] = mean.mean;
    out.scalars["mean_velocity_stderr"] = mean.stderr_;
    out.scalars["analytic_mean_velocity"] = u_mean_an;
    out.scalars["mean_velocity_rel_error"] = (mean.mean - u_mean_an) / u_mean_an;
    out.scalars["viscous_time"] = gap * gap / (std::numbers::pi * std::numbers::pi * nu);
    // Profile of the final state in bins across the gap, against the analytic one.
    const int bins = static_cast<int>(prm.integer("measure.bins"));
    std::vector<double> usum(static_cast<std::size_t>(bins), 0.0), zsum(usum), cnt(usum);
    for (std::size_t i = 0; i < p.n_fluid(); ++i) {
      const int b = std::clamp(static_cast<int>(p.z[i] / gap * bins), 0, bins - 1);
      usum[static_cast<std::size_t>(b)] += p.vx[i];
      zsum[static_cast<std::size_t>(b)] += p.z[i];
      cnt[static_cast<std::size_t>(b)] += 1.0;
    }
    auto analytic = [&](double z) {
      return channel_ ? g / (2.0 * nu) * z * (gap - z) : g / nu * z * (gap - 0.5 * z);
    };
    const double u_max_an = channel_ ? analytic(0.5 * gap) : analytic(gap);
    double worst = 0.0;
    // Least-squares parabola through the profile: its zero nearest the bottom wall, measured
    // from the wall surface (z = 0) into the wall, is the slip length.
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0, t0 = 0, t1 = 0, t2 = 0;
    for (int b = 0; b < bins; ++b) {
      const auto k = static_cast<std::size_t>(b);
      if (cnt[k] == 0.0) continue;
      const double z = zsum[k] / cnt[k], u = usum[k] / cnt[k];
      out.scalars["profile_z_" + std::to_string(b)] = z;
      out.scalars["profile_u_" + std::to_string(b)] = u;
      worst = std::max(worst, std::abs(u - analytic(z)) / u_max_an);
      s0 += 1; s1 += z; s2 += z * z; s3 += z * z * z; s4 += z * z * z * z;
      t0 += u; t1 += z * u; t2 += z * z * u;
    }
    out.scalars["profile_max_rel_error"] = worst;
    const double m[3][4] = {{s4, s3, s2, t2}, {s3, s2, s1, t1}, {s2, s1, s0, t0}};
    double a[3][4];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) a[r][c] = m[r][c];
    for (int c = 0; c < 3; ++c)  // Gauss elimination, 3×3 (well conditioned for these z)
      for (int r = c + 1; r < 3; ++r) {
        const double f = a[r][c] / a[c][c];
        for (int k = c; k < 4; ++k) a[r][k] -= f * a[c][k];
      }
    double coef[3];
    for (int r = 2; r >= 0; --r) {
      double v = a[r][3];
      for (int k = r + 1; k < 3; ++k) v -= a[r][k] * coef[k];
      coef[r] = v / a[r][r];
    }
    const double qa = coef[0], qb = coef[1], qc = coef[2];  // u ≈ qa z² + qb z + qc
    const double disc = qb * qb - 4.0 * qa * qc;
    if (qa != 0.0 && disc >= 0.0) {
      const double r1 = (-qb + std::sqrt(disc)) / (2.0 * qa), r2 = (-qb - std::sqrt(disc)) / (2.0 * qa);
      const double zero = std::abs(r1) < std::abs(r2) ? r1 : r2;
      out.scalars["slip_length"] = -zero;
    }
    out.texts["profile_method"] =
        "fluid velocities of the final state averaged in measure.bins slabs across the gap; profile_max_rel_error = "
        "max |u - u_analytic| / u_analytic_max; slip_length = distance from the wall surface into the wall at which "
        "the least-squares parabola through the profile vanishes; mean velocity averaged over the last measure.window";
  }

 private:
  bool channel_;
};

}  // namespace

const Scene& poiseuille_channel_scene() {
  static const WallFlow scene(true);
  return scene;
}
const Scene& nusselt_film_scene() {
  static const WallFlow scene(false);
  return scene;
}

}  // namespace fracsph::solver

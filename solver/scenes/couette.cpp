// couette_flow: plane Couette flow between two walls moving at ±U/2 along x, u(z) = U (z/H − ½),
// wall shear stress τ = μ U/H. Periodic in x and y; the geometry of poiseuille_channel (the wall
// surface half a spacing beyond the inner wall layer, H between the surfaces). The walls are
// Adami-style wall particles moving rigidly (SimulationState::moving_walls): advected by the
// integrator, counted by the neighbour upkeep, seen by the viscous term at their own velocity
// (zero model) or at 2 u_w − ṽ (extrapolated). The fluid starts on the lattice displaced by up
// to ±initial.jitter spacings per axis (physics version 8): started from the perfect lattice, the
// liquid of version 7 slides in layers across the 3 h gap and its wall stress swings by ±3.5%
// around 0.965 μ γ̇ with a period of ≈ 0.27 in strain (docs/liquid-model.md, "Physics version 8").
//
// Measured: τ from the force of the fluid on each wall per area (wall_stress.hpp), the shear rate
// from the velocity profile's slope in the bulk, their ratio (the viscosity) against
// fluid.viscosity, the binned profile against the linear one, the slip length.
// Flow-curve mode (ramp.levels = n ≥ 1): the wall speed in 2n − 1 steps, up from ramp.min_speed
// to wall_speed (log-spaced) and back down, ramp.level_time each; stress against shear rate at
// every level, and a Bingham fit τ = τ_y + η γ̇ on each branch: a static yield stress shows as
// τ_y on the way up, a dynamic one on the way down.
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "solver/scene.hpp"
#include "solver/wall_stress.hpp"
#include "solver/walls.hpp"

namespace fracsph::solver {
namespace {

constexpr int kBins = 8;  // profile bins across the gap (series columns bin_u_k, bin_z_k)

class CouetteFlow : public Scene {
 public:
  std::string name() const override { return "couette_flow"; }
  std::string summary() const override {
    return "plane Couette flow between walls moving at +-U/2: viscosity from the wall stress and the profile slope, "
           "slip, and a flow curve (wall speed ramped up and down)";
  }
  std::vector<ParamDecl> parameters() const override {
    using D = ParamDecl;
    return {
        D::real("gap_h", 4.0, 1.5, 50.0, "distance between the wall surfaces (h)"),
        D::real("period_h", 4.8, 2.4, 100.0,
                "periodic lengths along x and y (h), at least 2 (range + skin): 2.4 h, or 4.4 h with the long_range "
                "cohesion's H = 2 h"),
        D::real("wall_speed", 0.04, 1e-6, 1.0,
                "relative speed U of the walls (top +U/2, bottom -U/2 along x); flow curve: the top level"),
        D::choice("initial.profile", "rest", {"rest", "linear"},
                  "initial fluid velocity: at rest, or the linear Couette profile of the first level"),
        D::real("initial.jitter", 0.2, 0.0, 0.3,
                "random displacement of each fluid lattice site, per axis, uniform in +-jitter spacings (seeded hash; "
                "z stays inside the gap): the liquid starts disordered; from the perfect lattice (0) a thin gap's "
                "layers slide with a stress that swings +-3.5% with the strain"),
        D::integer("initial.seed", 1, 0, 1e9, "seed of the jitter"),
        D::real("fluid.viscosity", 1.0, 1e-6, 1e4, "dynamic viscosity mu: high, so the flow develops quickly"),
        D::real("wall.s_fs", 0.05, 0.0, 1.0, "fluid-solid strength s_fs of eq. (3)"),
        D::integer("wall.layers", 4, 1, 40, "wall thickness in lattice layers (5 up to physics version 10)"),
        D::choice("wall.velocity_model", "extrapolated", {"zero", "extrapolated"},
                  "wall velocity in the viscous term: the wall's own (zero), or Adami's 2 u_w minus the fluid's"),
        D::real("relax.time", 0.0, 0.0, 1e8,
                "set-up damping (none needed: the jittered lattice fills the gap, and at the scene's viscosity "
                "its fluctuations die out within a few time units)"),
        D::real("stop.end_time", 150.0, 0.0, 1e8,
                "simulated time; the flow settles in a few H^2/(4 pi^2 nu); flow curve: (2 ramp.levels - 1) "
                "ramp.level_time"),
        D::real("measure.window", 0.25, 0.01, 1.0, "steady mode: fraction of the run at its end that is averaged"),
        D::real("measure.bulk_margin_h", 0.5, 0.0, 10.0,
                "the profile slope is fitted to fluid particles farther than this from both wall surfaces (h)"),
        D::integer(
            "ramp.levels", 0, 0, 50,
            "flow curve: n levels up (ramp.min_speed to wall_speed, log-spaced) and n - 1 back down; 0 = steady"),
        D::real("ramp.min_speed", 0.004, 1e-6, 1.0, "flow curve: the relative wall speed of the lowest level"),
        D::real("ramp.level_time", 100.0, 1e-3, 1e8, "flow curve: the duration of each level"),
        D::real("ramp.window", 0.5, 0.01, 1.0, "flow curve: fraction of each level at its end that is averaged"),
    };
  }

  std::vector<ParamError> check(const Params& prm) const override {
    // The wall stress (wall_stress.hpp) does not count the wall core's force (wall_core.hpp).
    if (!wall_core_acts(prm)) return {};
    return {{"wall.s_fs", "wall.s_fs " + format_number(prm.real("wall.s_fs")) +
                              " makes the wall core act (wall weight above fluid.wall_core_onset " +
                              format_number(prm.real("fluid.wall_core_onset")) +
                              "), whose force the wall stress does not count; give s_fs 0.05 or below, or set "
                              "fluid.wall_core 0"}};
  }

  void build(const Params& prm, SimulationState& s) const override {
    const double dx = s.time_step.spacing;
    const double period = std::ceil(prm.real("period_h") / dx) * dx;
    require_periodic_length(prm, "period_h", period);
    const long layers = std::max(1L, std::lround(prm.real("gap_h") / dx));
    const long n = std::lround(period / dx);
    const double gap = static_cast<double>(layers) * dx;
    const double u0 = level_speed(prm, 0);
    const bool linear = prm.choice("initial.profile") == "linear";
    const double jitter = prm.real("initial.jitter") * dx;
    const auto seed = static_cast<std::uint64_t>(prm.integer("initial.seed"));
    std::uint64_t site = 0;
    s.neighbors.box.set(0, 0.0, period);
    s.neighbors.box.set(1, 0.0, period);
    for (long k = 0; k < layers; ++k)
      for (long i = 0; i < n; ++i)
        for (long j = 0; j < n; ++j, ++site) {
          const double z = (k + 0.5) * dx + jitter * lattice_jitter(seed, site, 2);
          s.particles.add(ParticleKind::Fluid,
                          s.neighbors.box.wrap(0, (i + 0.5) * dx + jitter * lattice_jitter(seed, site, 0)),
                          s.neighbors.box.wrap(1, (j + 0.5) * dx + jitter * lattice_jitter(seed, site, 1)), z);
          if (linear) s.particles.vx.back() = u0 * (z / gap - 0.5);
        }
    FlatWall bottom;
    bottom.x0 = bottom.y0 = 0.0;
    bottom.x1 = bottom.y1 = period;
    bottom.spacing = dx;
    bottom.layers = static_cast<int>(prm.integer("wall.layers"));
    bottom.z_top = -0.5 * dx;  // surface at z = 0
    add_flat_wall(s.particles, bottom);
    FlatWall top = bottom;
    top.z_top = gap + 0.5 * dx + (top.layers - 1) * dx;  // lowest layer half a spacing above z = gap
    add_flat_wall(s.particles, top);
    // The two walls move oppositely: their fixed wall–wall densities hold only if they share no
    // pair within h (gap + Δ ≥ h between the inner layers, which gap_h ≥ 1.5 guarantees).
    if (!walls_apart_across(s.particles, s.neighbors.box, 0.5 * gap))
      throw std::invalid_argument("couette_flow: the walls are closer than h; their wall-wall densities would change");
    compute_wall_base_density(s.particles, s.neighbors.box, s.threads);
    s.model.s_fs = prm.real("wall.s_fs");
    s.model.extrapolated_wall_velocity = prm.choice("wall.velocity_model") == "extrapolated";
    s.moving_walls = true;
    s.domain.lo[2] = -2.0;
    s.domain.hi[2] = gap + 2.0;
    s.scene_state["gap"] = gap;
    s.scene_state["area"] = period * period;
    s.scene_state["wall.travel_expected"] = 0.0;
    s.scene_state["wall.speed"] = u0;
    const WallMeans w = wall_means(s);
    s.scene_state["wall.x0_top"] = w.top;
    s.scene_state["wall.x0_bottom"] = w.bottom;
  }

  void update_schedules(const Params& prm, SimulationState& s) const override {
    s.damping = s.time < prm.real("relax.time") ? prm.real("relax.damping") : 0.0;
    const double u = level_speed(prm, level_at(prm, s.time));
    Particles& p = s.particles;
    const double split = 0.5 * s.scene_state.at("gap");
    for (std::size_t i = p.n_fluid(); i < p.size(); ++i) p.wall_vx[i] = p.z[i] < split ? -0.5 * u : 0.5 * u;
    s.scene_state["wall.speed"] = u;
    s.scene_state["wall.travel_expected"] += u * s.dt;  // the step about to be taken moves them by this
  }

  // The moving walls do work on the fluid: the energy budget never balances.
  double energy_conserved_from(const Params&) const override { return std::numeric_limits<double>::infinity(); }
  double nonaffine_window_from(const Params& prm) const override { return prm.real("relax.time"); }

  std::vector<std::string> sample_columns() const override {
    std::vector<std::string> c = {"wall_speed", "wall_stress",   "wall_normal_stress",
                                  "shear_rate", "mean_velocity", "level"};
    for (int b = 0; b < kBins; ++b) c.push_back("bin_u_" + std::to_string(b));
    for (int b = 0; b < kBins; ++b) c.push_back("bin_z_" + std::to_string(b));
    return c;
  }

  void sample(const Params& prm, const SimulationState& s, std::vector<double>& row) const override {
    const Particles& p = s.particles;
    const double gap = s.scene_state.at("gap"), area = s.scene_state.at("area");
    const WallForces f = forces_on_walls(p, s.neighbors, s.model, s.far_attraction, s.far_neighbors, 0.5 * gap);
    // τ_xz: the fluid drags the top wall back (force −τA) and the bottom one forward (+τA).
    const double tau = (f.below[0] - f.above[0]) / (2.0 * area);
    const double normal = (f.below[2] - f.above[2]) / (2.0 * area);  // > 0: the fluid pushes the walls apart
    const double margin = prm.real("measure.bulk_margin_h");
    double n = 0, sz = 0, su = 0, szz = 0, szu = 0, mean = 0.0;
    double bu[kBins] = {}, bz[kBins] = {}, bc[kBins] = {};
    for (std::size_t i = 0; i < p.n_fluid(); ++i) {
      const double z = p.z[i], u = p.vx[i];
      mean += u;
      const int b = std::clamp(static_cast<int>(z / gap * kBins), 0, kBins - 1);
      bu[b] += u;
      bz[b] += z;
      bc[b] += 1.0;
      if (z < margin || z > gap - margin) continue;
      n += 1, sz += z, su += u, szz += z * z, szu += z * u;
    }
    const double den = n * szz - sz * sz;
    const double slope = n >= 2 && den > 0.0 ? (n * szu - sz * su) / den : std::numeric_limits<double>::quiet_NaN();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    row.insert(row.end(), {s.scene_state.at("wall.speed"), tau, normal, slope,
                           p.n_fluid() ? mean / static_cast<double>(p.n_fluid()) : 0.0,
                           static_cast<double>(level_at(prm, s.time))});
    for (int b = 0; b < kBins; ++b) row.push_back(bc[b] > 0 ? bu[b] / bc[b] : nan);
    for (int b = 0; b < kBins; ++b) row.push_back(bc[b] > 0 ? bz[b] / bc[b] : nan);
  }

  void finish(const Params& prm, const SimulationState& s, RunResult& out) const override {
    const double mu = prm.real("fluid.viscosity"), gap = s.scene_state.at("gap");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.scalars["gap"] = gap;
    out.scalars["relaxation_time"] =
        gap * gap * prm.real("fluid.density") / (4.0 * std::numbers::pi * std::numbers::pi * mu);
    // The walls' relative travel (top minus bottom, unwrapped) against ∫U dt.
    const WallMeans w = wall_means(s);
    const double travel = (w.top - s.scene_state.at("wall.x0_top")) - (w.bottom - s.scene_state.at("wall.x0_bottom"));
    const double expected = s.scene_state.at("wall.travel_expected");
    out.scalars["wall_travel"] = travel;
    out.scalars["wall_travel_expected"] = expected;
    out.scalars["wall_travel_rel_error"] = expected != 0.0 ? (travel - expected) / expected : nan;

    const long n = prm.integer("ramp.levels");
    // The window of the steady measurement (steady mode) or of the last level (profile, slip).
    double from = s.time - prm.real("measure.window") * s.time, to = s.time;
    if (n >= 1) {
      const int last = level_at(prm, s.time);
      const LevelWindow lw = level_window(prm, s, last);
      from = lw.from;
      to = lw.to;
    }
    const double u = s.scene_state.at("wall.speed");
    const double tau = window_mean(s.series, "wall_stress", from, to);
    const double rate = window_mean(s.series, "shear_rate", from, to);
    out.scalars["wall_speed"] = u;
    out.scalars["nominal_shear_rate"] = u / gap;
    out.scalars["analytic_wall_stress"] = mu * u / gap;
    out.scalars["wall_stress"] = tau;
    if (n == 0) out.scalars["wall_stress_stderr"] = window_stats(s.series, "wall_stress", from).stderr_;
    out.scalars["wall_normal_stress"] = window_mean(s.series, "wall_normal_stress", from, to);
    out.scalars["shear_rate"] = rate;
    out.scalars["viscosity_from_stress"] = tau / (u / gap);
    out.scalars["viscosity_from_stress_rel_error"] = tau / (u / gap) / mu - 1.0;
    out.scalars["viscosity_from_profile"] = rate != 0.0 ? tau / rate : nan;
    out.scalars["viscosity_rel_error"] = rate != 0.0 ? tau / rate / mu - 1.0 : nan;
    out.scalars["slip_length"] = rate != 0.0 ? 0.5 * (u / rate - gap) : nan;
    out.scalars["measure_from_time"] = from;
    // Time-averaged binned profile against u(z) = U (z/H − ½) at the bins' mean heights.
    double worst = 0.0;
    for (int b = 0; b < kBins; ++b) {
      const double ub = window_mean(s.series, "bin_u_" + std::to_string(b), from, to);
      const double zb = window_mean(s.series, "bin_z_" + std::to_string(b), from, to);
      out.scalars["profile_z_" + std::to_string(b)] = zb;
      out.scalars["profile_u_" + std::to_string(b)] = ub;
      if (std::isfinite(ub) && std::isfinite(zb))
        worst = std::max(worst, std::abs(ub - u * (zb / gap - 0.5)) / (0.5 * u));
    }
    out.scalars["profile_max_rel_error"] = worst;
    out.texts["couette_method"] =
        "wall_stress = (F_bottom - F_top)_x / (2 A): F the force of the fluid on each wall (pressure, eq. 3 pair "
        "force, "
        "Morris viscosity, far attraction) per area A; shear_rate = least-squares slope of v_x against z of the fluid "
        "farther than measure.bulk_margin_h from the walls; viscosity_from_profile = wall_stress / shear_rate, "
        "viscosity_from_stress = wall_stress / (U/H); slip_length = (U/shear_rate - H)/2; profile_max_rel_error = "
        "max over " +
        std::to_string(kBins) +
        " bins of |u - U (z/H - 1/2)| / (U/2), time-averaged; steady mode: averages "
        "over the last measure.window of the run; flow curve: over the last ramp.window of each level (the last level "
        "for the unprefixed results)";
    if (n >= 1) flow_curve(prm, s, out);
  }

 private:
  struct WallMeans {
    double top = 0.0, bottom = 0.0;
  };
  static WallMeans wall_means(const SimulationState& s) {
    const Particles& p = s.particles;
    const double split = 0.5 * s.scene_state.at("gap"), lx = s.neighbors.box.length[0];
    WallMeans w;
    double nt = 0.0, nb = 0.0;
    for (std::size_t i = p.n_fluid(); i < p.size(); ++i) {
      const double x = p.x[i] + lx * p.image_x[i];
      if (p.z[i] < split)
        w.bottom += x, nb += 1.0;
      else
        w.top += x, nt += 1.0;
    }
    w.top /= std::max(nt, 1.0);
    w.bottom /= std::max(nb, 1.0);
    return w;
  }

  static int level_count(const Params& prm) {
    const long n = prm.integer("ramp.levels");
    return n <= 0 ? 1 : static_cast<int>(2 * n - 1);
  }
  // The level in force at time t (the last one stays until the end).
  static int level_at(const Params& prm, double t) {
    if (prm.integer("ramp.levels") <= 0) return 0;
    const double since = t - prm.real("relax.time");
    if (since <= 0.0) return 0;
    const double k = std::floor(since / prm.real("ramp.level_time"));
    return static_cast<int>(std::min(k, static_cast<double>(level_count(prm) - 1)));
  }
  // The relative wall speed of level l: up from ramp.min_speed to wall_speed, then back down.
  static double level_speed(const Params& prm, int l) {
    const long n = prm.integer("ramp.levels");
    const double top = prm.real("wall_speed");
    if (n <= 1) return top;
    const long k = l < n ? l : 2 * n - 2 - l;
    const double lo = prm.real("ramp.min_speed");
    return lo * std::pow(top / lo, static_cast<double>(k) / static_cast<double>(n - 1));
  }
  struct LevelWindow {
    double from = 0.0, to = 0.0;
    bool reached = false;
  };
  static LevelWindow level_window(const Params& prm, const SimulationState& s, int l) {
    const double t0 = prm.real("relax.time") + l * prm.real("ramp.level_time");
    const double t1 = l == level_count(prm) - 1 ? s.time : t0 + prm.real("ramp.level_time");
    LevelWindow w;
    w.to = t1;
    w.from = t1 - prm.real("ramp.window") * (t1 - t0);
    w.reached = t1 <= s.time && t1 > t0;
    return w;
  }

  static void flow_curve(const Params& prm, const SimulationState& s, RunResult& out) {
    const double mu = prm.real("fluid.viscosity"), gap = s.scene_state.at("gap");
    const long n = prm.integer("ramp.levels");
    const int levels = level_count(prm);
    // Least squares τ = τ_y + η γ̇ over one branch.
    struct Fit {
      double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
      void add(double x, double y) { n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y; }
    } up, down;
    int done = 0;
    double worst = 0.0, lowest = std::numeric_limits<double>::infinity();
    for (int l = 0; l < levels; ++l) {
      const LevelWindow w = level_window(prm, s, l);
      if (!w.reached) continue;
      const double u = level_speed(prm, l);
      const double tau = window_mean(s.series, "wall_stress", w.from, w.to);
      const double rate = window_mean(s.series, "shear_rate", w.from, w.to);
      const std::string k = "level_" + std::to_string(l) + "_";
      out.scalars[k + "wall_speed"] = u;
      out.scalars[k + "nominal_shear_rate"] = u / gap;
      out.scalars[k + "wall_stress"] = tau;
      out.scalars[k + "shear_rate"] = rate;
      out.scalars[k + "viscosity"] = rate != 0.0 ? tau / rate : std::numeric_limits<double>::quiet_NaN();
      out.scalars[k + "branch"] = l < n - 1 ? 1.0 : l == n - 1 ? 0.0 : -1.0;  // up, top, down
      if (l <= n - 1) up.add(rate, tau);
      if (l >= n - 1) down.add(rate, tau);
      if (rate != 0.0 && std::isfinite(tau / rate)) worst = std::max(worst, std::abs(tau / rate / mu - 1.0));
      lowest = std::min(lowest, tau);
      ++done;
    }
    out.scalars["flow_curve_levels"] = levels;
    out.scalars["flow_curve_levels_done"] = done;
    out.scalars["flow_curve_viscosity_used"] = mu;  // the μ every level is compared with (reports read it)
    if (done > 0) {
      out.scalars["flow_curve_viscosity_max_rel_error"] = worst;
      out.scalars["flow_curve_min_wall_stress"] = lowest;
    }
    auto bingham = [&](const Fit& f, const std::string& branch) {
      const double den = f.n * f.sxx - f.sx * f.sx;
      if (f.n < 2 || !(den > 0.0)) return;
      const double eta = (f.n * f.sxy - f.sx * f.sy) / den;
      out.scalars["yield_stress_" + branch] = (f.sy - eta * f.sx) / f.n;
      out.scalars["plastic_viscosity_" + branch] = eta;
    };
    bingham(up, "up");
    bingham(down, "down");
    out.texts["flow_curve_method"] =
        "level_<l>_*: wall_stress and shear_rate averaged over the last ramp.window of level l (levels 0 .. n-1 up, "
        "n .. 2n-2 down; branch +1 up, 0 top, -1 down); yield_stress_up/down and plastic_viscosity_up/down: "
        "least-squares Bingham line wall_stress = yield_stress + plastic_viscosity * shear_rate over the levels of "
        "each "
        "branch (the top level in both): a static yield stress shows on the way up, a dynamic one on the way down";
  }
};

}  // namespace

const Scene& couette_flow_scene() {
  static const CouetteFlow scene;
  return scene;
}

}  // namespace fracsph::solver

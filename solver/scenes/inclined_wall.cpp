// Scene inclined_wall (paper Sec. IV, Fig. 5–6): the drop of sessile_droplet on a wall inclined
// by α, simplest as a horizontal wall with gravity rotated by α (physics.md). The wall is
// periodic along the slope, so the domain does not grow with the distance travelled. The static
// contact angle is measured before gravity; then the front is tracked and the terminal
// velocity found by the exponential fit of velocity_fit.hpp.
#include <limits>
#include <cmath>
#include <numbers>
#include <sstream>

#include "solver/diagnostics.hpp"
#include "solver/kernel.hpp"
#include "solver/scene.hpp"
#include "solver/scenes/drop_on_wall.hpp"
#include "solver/simulation.hpp"
#include "solver/velocity_fit.hpp"

namespace fracsph::solver {
namespace {

class InclinedWall final : public Scene {
 public:
  std::string name() const override { return "inclined_wall"; }
  std::string summary() const override {
    return "drop sliding down a wall inclined by alpha: front tracking, terminal velocity, Ca vs Bo sin(alpha)";
  }

  std::vector<ParamDecl> parameters() const override {
    using D = ParamDecl;
    auto d = drop_on_wall_parameters();
    d.push_back(D::real("inclination_deg", 40.0, 0.0, 90.0, "wall inclination alpha from the horizontal"));
    d.push_back(D::real("wall.length_h", 0.0, 0.0, 1e4,
                        "period of the wall along the slope; 0 = 4 R + 10 h (the drop never meets itself)"));
    d.push_back(D::real("stop.end_time", 3000.0, 0.0, 1e8, "simulated time at which the run stops"));
    d.push_back(D::real("stop.terminal_velocity_rel_tol", 0.02, 0.0, 1.0,
                        "stop once the fitted terminal velocity is known to this relative tolerance (0 = off)"));
    d.push_back(D::real("measure.front_quantile", 0.99, 0.5, 1.0,
                        "front = this quantile of the fluid positions along the slope (one stray particle does not move it)"));
    d.push_back(D::real("measure.min_fit_time", 300.0, 10.0, 1e6,
                        "sliding time at full gravity before the terminal velocity is fitted"));
    d.push_back(D::real("measure.convergence_lag", 100.0, 1.0, 1e6,
                        "v_inf counts as converged when the fit now and the fit this much earlier agree"));
    d.push_back(D::real("measure.last_velocity_window", 100.0, 1.0, 1e6, "window of the last measured velocity"));
    return d;
  }

  void build(const Params& prm, SimulationState& s) const override {
    const double r = drop_radius_for(prm);
    const double len = prm.real("wall.length_h") > 0.0 ? prm.real("wall.length_h") : 4.0 * r + 10.0;
    // The drop must fit in one period with a kernel support to spare: otherwise it starts out
    // overlapping its own periodic image (and particles outside the periodic box).
    if (len < 2.0 * r + kernel_support) {
      std::ostringstream m;
      m << "'wall.length_h' must be 0 (= 4 R + 10 h) or at least 2 R + h = " << 2.0 * r + kernel_support
        << " for this drop (R = " << r << " h); got " << len;
      throw InvalidParameters({ParamError{"wall.length_h", m.str()}});
    }
    build_drop_on_wall(prm, s, len);
  }

  void update_schedules(const Params& prm, SimulationState& s) const override {
    const double a = prm.real("inclination_deg") * std::numbers::pi / 180.0;
    const double down_slope[3] = {std::sin(a), 0.0, -std::cos(a)};
    drop_on_wall_schedule(prm, s, s.scene_state.at("gravity"), down_slope);
  }

  std::vector<std::string> sample_columns() const override {
    return {"s_fs",          "gravity",          "front_x",           "centre_x",           "rear_x",
            "droplet_height", "base_length",      "contact_angle_cap_deg", "contact_angle_fit_deg", "below_wall",
            "film_fraction"};
  }

  void sample(const Params& prm, const SimulationState& s, std::vector<double>& row) const override {
    const Particles& p = s.particles;
    const std::vector<double> xs = unwrapped_x(p, s.neighbors.box);
    const double q = prm.real("measure.front_quantile");
    const double front = fluid_quantile(p, xs, q), rear = fluid_quantile(p, xs, 1.0 - q);
    double centre = 0.0;
    for (double v : xs) centre += v / static_cast<double>(xs.size());
    const double surface = s.scene_state.at("wall_surface");
    const DropShape d = sessile_drop_shape(p, xs, surface, s.time_step.spacing);
    // Film: fluid left more than one base radius + 2 h behind the centre, on the wall.
    std::size_t film = 0;
    for (std::size_t i = 0; i < xs.size(); ++i)
      if (xs[i] < centre - d.base_radius - 2.0 && p.z[i] < surface + 1.0) ++film;
    const double g = std::sqrt(s.model.gravity[0] * s.model.gravity[0] + s.model.gravity[2] * s.model.gravity[2]);
    row.insert(row.end(), {s.model.s_fs, g, front, centre, rear, d.height, front - rear, d.contact_angle_cap,
                           d.contact_angle_fit, static_cast<double>(d.below_wall),
                           xs.empty() ? 0.0 : static_cast<double>(film) / static_cast<double>(xs.size())});
  }

  std::optional<std::string> stop_reason(const Params& prm, const SimulationState& s) const override {
    const double tol = prm.real("stop.terminal_velocity_rel_tol");
    if (tol <= 0.0 || s.series.rows.empty()) return std::nullopt;
    // Refit only right after every fifth sample: the fits are cheap, but not per step.
    if (s.series.rows.back()[1] != static_cast<double>(s.step) || s.series.rows.size() % 5 != 0) return std::nullopt;
    if (converged(prm, s.series, s.time)) return "terminal_velocity_converged";
    return std::nullopt;
  }

  [[nodiscard]] double energy_conserved_from(const Params& prm) const override {
    // After the set-up (damping, s_fs ramp) and the gravity ramp.
    return std::max(drop_on_wall_settled_time(prm), prm.real("ramp.s_fs_time"));
  }
  void finish(const Params& prm, const SimulationState& s, RunResult& out) const override {
    const double mu = prm.real("fluid.viscosity"), sigma = prm.real("fluid.surface_tension");
    const double rho = prm.real("fluid.density"), volume = s.scene_state.at("volume");
    const double alpha = prm.real("inclination_deg") * std::numbers::pi / 180.0;
    const double t0 = sliding_start(prm);
    const TerminalVelocityFit fit = fit_front(s.series, t0, s.time);
    const double window = prm.real("measure.last_velocity_window");
    const LineFit last = fit_line(column(s.series, "time", s.time - window, s.time),
                                  column(s.series, "front_x", s.time - window, s.time));
    const LineFit com = fit_line(column(s.series, "time", s.time - window, s.time),
                                 column(s.series, "centre_x", s.time - window, s.time));
    const double v = fit.ok ? fit.v_inf : last.slope;
    out.scalars["front_velocity"] = v;
    out.scalars["front_velocity_stderr"] = fit.ok ? fit.v_inf_stderr : last.slope_stderr;
    out.scalars["velocity_time_constant"] = fit.tau;
    out.scalars["velocity_time_constant_stderr"] = fit.tau_stderr;
    out.scalars["velocity_fit_points"] = fit.points;
    out.scalars["velocity_fit_rms"] = fit.rms;
    out.scalars["velocity_fit_tau_at_bound"] = fit.tau_at_bound ? 1.0 : 0.0;
    out.scalars["last_velocity"] = last.slope;
    out.scalars["last_velocity_stderr"] = last.slope_stderr;
    out.scalars["centre_of_mass_velocity"] = com.slope;
    out.scalars["capillary_number"] = mu * v / sigma;                           // Ca = μ v / σ
    out.scalars["bond_number"] = prm.real("bond");                              // eq. (8)
    out.scalars["bond_sin_alpha"] = prm.real("bond") * std::sin(alpha);
    out.scalars["reynolds_number"] = rho * v * std::cbrt(volume) / mu;          // eq. (11)
    if (prm.real("bond") * std::sin(alpha) > 0.0)
      out.scalars["ca_over_bo_sin_alpha"] = mu * v / sigma / (prm.real("bond") * std::sin(alpha));
    out.scalars["steady"] = converged(prm, s.series, s.time) ? 1.0 : 0.0;
    out.scalars["gravity"] = s.scene_state.at("gravity");
    out.scalars["surface_tension_used"] = sigma;
    out.scalars["droplet_radius"] = drop_radius_for(prm);
    out.scalars["s_fs"] = prm.real("wall.s_fs");
    out.scalars["inclination_deg"] = prm.real("inclination_deg");
    // Static contact angle: the end of set-up, before gravity (for the scaling table).
    const double relax = prm.real("relax.time");
    out.scalars["static_contact_angle_fit_deg"] = window_mean(s.series, "contact_angle_fit_deg", relax - 30.0, relax);
    out.scalars["static_contact_angle_cap_deg"] = window_mean(s.series, "contact_angle_cap_deg", relax - 30.0, relax);
    out.scalars["contact_angle_deg"] = out.scalars["static_contact_angle_fit_deg"];
    // How settled the drop was when gravity came on: the relative change of its height over the
    // 30 time units before. Much above 1% means set-up was too short for a static angle.
    const double h_end = window_mean(s.series, "droplet_height", relax - 10.0, relax);
    const double h_before = window_mean(s.series, "droplet_height", relax - 40.0, relax - 30.0);
    out.scalars["static_height_drift"] = std::abs(h_end - h_before) / h_end;
    // Shape at the end (the moving drop).
    out.scalars["droplet_height"] = window_mean(s.series, "droplet_height", s.time - window, s.time);
    out.scalars["base_length"] = window_mean(s.series, "base_length", s.time - window, s.time);
    out.scalars["film_fraction"] = window_mean(s.series, "film_fraction", s.time - window, s.time);
    out.scalars["fluid_below_wall"] = s.series.rows.empty() ? 0.0 : s.series.rows.back()[static_cast<std::size_t>(s.series.column("below_wall"))];
    out.texts["front_velocity_method"] =
        "front = measure.front_quantile of the unwrapped fluid x along the slope; front_velocity = v_inf of "
        "x(t) = x0 + v_inf t - B (1 - exp(-t/tau)) fitted (golden section on tau, least squares) from full gravity on; "
        "last_velocity = linear fit over measure.last_velocity_window";
  }

 private:
  static double sliding_start(const Params& prm) { return drop_on_wall_settled_time(prm); }

  static std::vector<double> column(const TimeSeries& s, const std::string& name, double t0, double t1) {
    std::vector<double> out;
    const int c = s.column(name), ct = s.column("time");
    for (const auto& row : s.rows)
      if (row[static_cast<std::size_t>(ct)] >= t0 && row[static_cast<std::size_t>(ct)] <= t1)
        out.push_back(row[static_cast<std::size_t>(c)]);
    return out;
  }

  static TerminalVelocityFit fit_front(const TimeSeries& s, double t0, double t1) {
    return fit_terminal_velocity(column(s, "time", t0, t1), column(s, "front_x", t0, t1), 5.0, 2e4);
  }

  // Converged: the fit over the sliding phase now and the one that ended convergence_lag earlier
  // agree within the tolerance, and the standard error is within it too.
  static bool converged(const Params& prm, const TimeSeries& s, double now) {
    const double t0 = sliding_start(prm), tol = prm.real("stop.terminal_velocity_rel_tol");
    const double lag = prm.real("measure.convergence_lag");
    if (tol <= 0.0 || now - lag < t0 + prm.real("measure.min_fit_time")) return false;
    const TerminalVelocityFit a = fit_front(s, t0, now), b = fit_front(s, t0, now - lag);
    if (!a.ok || !b.ok || a.v_inf <= 0.0) return false;
    return std::abs(a.v_inf - b.v_inf) <= tol * a.v_inf && a.v_inf_stderr <= tol * a.v_inf;
  }
};

}  // namespace

const Scene& inclined_wall_scene() {
  static const InclinedWall scene;
  return scene;
}

}  // namespace fracsph::solver

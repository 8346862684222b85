// Scene shear_wave: a decaying transverse wave in a fully periodic box of liquid, the test that
// tells a liquid from a solid. A Newtonian liquid started with v_x = U sin(k z) keeps its profile
// and decays as exp(−ν k² t), ν = μ/ρ (k = 2π/L_z, no oscillation: the transverse mode is purely
// diffusive); an elastic solid of shear modulus G oscillates at ω = k √(G/ρ), and a solid with
// a yield stress τ_y stops once the wave's stress μ U k falls below τ_y.
// The amplitude is A(t) = (2/N) Σ v_x sin(k z) over the fluid; the decay rate is the slope of
// ln |A| over the fit window, compared with ν k². With the pairwise force on, the box holds the
// liquid at its lattice density (the pair force adds pressure, no free surface).
#include <cmath>
#include <cstdint>
#include <numbers>

#include "solver/scene.hpp"

namespace fracsph::solver {
namespace {

class ShearWave final : public Scene {
 public:
  std::string name() const override { return "shear_wave"; }
  std::string summary() const override {
    return "decaying shear wave in a periodic box: decay rate against nu k^2 (liquid) or oscillation (solid)";
  }

  std::vector<ParamDecl> parameters() const override {
    using D = ParamDecl;
    return {
        D::real("box_h", 4.8, 2.4, 40.0,
                "edge of the cubic periodic box (h), at least 2 (range + skin): 2.4 h, or 4.4 h with the long_range "
                "cohesion's H = 2 h; the wave's wavelength is the box"),
        D::real("amplitude", 0.01, 1e-8, 1.0, "initial velocity amplitude U of v_x = U sin(2 pi z / L)"),
        D::real("fluid.viscosity", 1.0, 1e-6, 1e4, "dynamic viscosity mu"),
        D::real("initial.jitter", 0.2, 0.0, 0.45,
                "random displacement of each lattice site, per axis, uniform in +-jitter spacings (seeded hash): "
                "the simple-cubic lattice is unstable in shear, so the wave starts from a relaxed disordered liquid"),
        D::integer("initial.seed", 1, 0, 1e9, "seed of the jitter"),
        D::real("relax.time", 100.0, 0.0, 1e8, "set-up with velocity damping, after which the wave is started"),
        D::real("stop.end_time", 150.0, 0.0, 1e8,
                "simulated time (the set-up, then at mu = 1, box 4 h, three Newtonian decay times 1/(nu k^2) = 50)"),
        D::real("measure.fit_from", 0.1, 0.0, 0.9,
                "the decay rate is fitted from this fraction of the run on (after the start-up transient)"),
    };
  }

  void build(const Params& prm, SimulationState& s) const override {
    const double dx = s.time_step.spacing;
    const long n = std::max(4L, std::lround(prm.real("box_h") / dx));
    const double length = static_cast<double>(n) * dx;
    require_periodic_length(prm, "box_h", length);
    for (int d = 0; d < 3; ++d) s.neighbors.box.set(d, 0.0, length);
    const double jitter = prm.real("initial.jitter") * dx;
    const auto seed = static_cast<std::uint64_t>(prm.integer("initial.seed"));
    std::uint64_t site = 0;
    auto uniform = [&](int axis) { return lattice_jitter(seed, site, axis); };
    for (long i = 0; i < n; ++i)
      for (long j = 0; j < n; ++j)
        for (long k = 0; k < n; ++k, ++site)
          s.particles.add(ParticleKind::Fluid, s.neighbors.box.wrap(0, (i + 0.5) * dx + jitter * uniform(0)),
                          s.neighbors.box.wrap(1, (j + 0.5) * dx + jitter * uniform(1)),
                          s.neighbors.box.wrap(2, (k + 0.5) * dx + jitter * uniform(2)));
    s.scene_state["length"] = length;
    s.scene_state["wave_started"] = 0.0;
  }

  void update_schedules(const Params& prm, SimulationState& s) const override {
    const bool relaxing = s.time < prm.real("relax.time");
    s.damping = relaxing ? prm.real("relax.damping") : 0.0;
    if (!relaxing && s.scene_state["wave_started"] == 0.0) {
      // Start the wave on top of whatever the set-up left (a state, so a restart does the same).
      const double k = 2.0 * std::numbers::pi / s.scene_state.at("length"), u = prm.real("amplitude");
      Particles& p = s.particles;
      for (std::size_t i = 0; i < p.n_fluid(); ++i) p.vx[i] += u * std::sin(k * p.z[i]);
      s.scene_state["wave_started"] = 1.0;
      s.scene_state["wave_start_time"] = s.time;
    }
  }

  // The wave is started at the first step at or after relax.time, after which nothing changes;
  // one time unit later (~20 steps) every sample has it.
  double energy_conserved_from(const Params& prm) const override { return prm.real("relax.time") + 1.0; }

  std::vector<std::string> sample_columns() const override { return {"amplitude", "amplitude_cos"}; }

  void sample(const Params&, const SimulationState& s, std::vector<double>& row) const override {
    const Particles& p = s.particles;
    const double k = 2.0 * std::numbers::pi / s.scene_state.at("length");
    double a = 0.0, b = 0.0;
    for (std::size_t i = 0; i < p.n_fluid(); ++i) {
      a += p.vx[i] * std::sin(k * p.z[i]);
      b += p.vx[i] * std::cos(k * p.z[i]);
    }
    const double nf = static_cast<double>(std::max<std::size_t>(1, p.n_fluid()));
    row.push_back(2.0 * a / nf);
    row.push_back(2.0 * b / nf);
  }

  void finish(const Params& prm, const SimulationState& s, RunResult& out) const override {
    const double rate_an = predicted_rate(prm, s);
    out.scalars["analytic_decay_rate"] = rate_an;
    out.scalars["wave_number"] = 2.0 * std::numbers::pi / s.scene_state.at("length");
    if (s.scene_state.at("wave_started") == 0.0) return;
    const double t0 = s.scene_state.at("wave_start_time");
    const double from = t0 + prm.real("measure.fit_from") * (s.time - t0);
    const int ct = s.series.column("time"), ca = s.series.column("amplitude");
    // Least squares of ln|A| against t over the window; the sign changes of A count oscillations.
    double n = 0, st = 0, sl = 0, stt = 0, stl = 0;
    int sign_changes = 0;
    double last = 0.0, a_start = 0.0, a_end = 0.0;
    for (const auto& row : s.series.rows) {
      const double t = row[static_cast<std::size_t>(ct)], a = row[static_cast<std::size_t>(ca)];
      if (t < t0) continue;
      if (a_start == 0.0) a_start = a;
      if (last != 0.0 && a * last < 0.0) ++sign_changes;
      last = a;
      a_end = a;
      if (t < from || a == 0.0) continue;
      const double l = std::log(std::abs(a));
      n += 1, st += t, sl += l, stt += t * t, stl += t * l;
    }
    out.scalars["amplitude_start"] = a_start;
    out.scalars["amplitude_end"] = a_end;
    out.scalars["amplitude_sign_changes"] = sign_changes;
    const double den = n * stt - st * st;
    if (n >= 3 && den > 0.0) {
      const double rate = -(n * stl - st * sl) / den;
      out.scalars["decay_rate"] = rate;
      out.scalars["decay_rate_rel_error"] = (rate - rate_an) / rate_an;
    }
    out.texts["decay_method"] =
        "A(t) = (2/N) sum v_x sin(k z); decay_rate = -slope of ln|A| against t from measure.fit_from of the run on; "
        "analytic_decay_rate = nu k^2 (nu = mu / fluid.density); amplitude_sign_changes > 0 means the wave oscillated";
  }

 private:
  static double predicted_rate(const Params& prm, const SimulationState& s) {
    const double k = 2.0 * std::numbers::pi / s.scene_state.at("length");
    return prm.real("fluid.viscosity") / prm.real("fluid.density") * k * k;
  }
};

}  // namespace

const Scene& shear_wave_scene() {
  static const ShearWave scene;
  return scene;
}

}  // namespace fracsph::solver

#include "solver/stability.hpp"

#include <cmath>
#include <sstream>

#include "solver/integrator.hpp"

namespace fracsph::solver {

namespace {
Instability make(const SimulationState& s, std::string quantity, long particle, double value,
                 std::string detail) {
  return Instability{s.step, s.time, std::move(quantity), particle, value, std::move(detail)};
}
}  // namespace

std::optional<Instability> check_stability(const SimulationState& s) {
  const Particles& p = s.particles;
  const double rho_max = s.model.eos.max_valid_density();
  const double m = s.model.particle_mass;  // densities reported in mass units (forces.hpp)
  for (std::size_t i = 0; i < p.size(); ++i) {
    const long id = static_cast<long>(p.id[i]);
    if (!std::isfinite(p.rho[i]) || !std::isfinite(p.p[i]))
      return make(s, "density", id, m * p.rho[i], "density or pressure is not finite");
    if (p.rho[i] > rho_max)
      return make(s, "density", id, m * p.rho[i],
                  "density beyond the equation of state's valid range (max " + std::to_string(m * rho_max) + ")");
    if (i >= p.n_fluid()) continue;
    if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(p.z[i]))
      return make(s, "position", id, p.x[i], "position is not finite");
    if (!std::isfinite(p.vx[i]) || !std::isfinite(p.vy[i]) || !std::isfinite(p.vz[i]))
      return make(s, "velocity", id, p.vx[i], "velocity is not finite");
    if (!std::isfinite(p.ax[i]) || !std::isfinite(p.ay[i]) || !std::isfinite(p.az[i]))
      return make(s, "acceleration", id, p.ax[i], "acceleration is not finite");
    const double pos[3] = {p.x[i], p.y[i], p.z[i]};
    for (int d = 0; d < 3; ++d)
      if (pos[d] < s.domain.lo[d] || pos[d] > s.domain.hi[d]) {
        // Which face: a drop steered off a strip's side (y), lifted off or through its wall (z).
        std::ostringstream m;
        m << "fluid particle left the domain through its " << (pos[d] < s.domain.lo[d] ? "lower" : "upper") << ' '
          << "xyz"[d] << " face ("
          << "xyz"[d] << " in [" << s.domain.lo[d] << ", " << s.domain.hi[d] << "])";
        return make(s, "domain", id, pos[d], m.str());
      }
  }
  // A fixed time step is not chosen by the stability limits, so check it against the acoustic one
  // on the particle spacing, Δ/(c_max + |v|_max) (a Courant number above 1; the adaptive step
  // takes cfl = 0.25 of it). Measured: the version-3 liquid runs ten times the stable step on an
  // inclined wall to the end without diverging, so without this its result would pass as ok.
  if (s.time_step.fixed_dt > 0.0) {
    const TimeStepChoice c = choose_time_step(s);
    const double acoustic = s.time_step.spacing / (c.c_max + c.v_max);
    if (s.time_step.fixed_dt > acoustic)
      return make(s, "time_step", -1, s.time_step.fixed_dt,
                  "the fixed time step is above the acoustic limit spacing/(c + |v|) = " + std::to_string(acoustic));
  }
  if (!(s.dt >= s.time_step.dt_floor))
    return make(s, "time_step", -1, s.dt, "time step collapsed below its floor " + std::to_string(s.time_step.dt_floor));
  return std::nullopt;
}

std::string describe(const Instability& u) {
  std::ostringstream o;
  o << u.quantity << " diverged at step " << u.step << ", t = " << u.time;
  if (u.particle >= 0) o << ", particle " << u.particle;
  o << ": " << u.detail << " (value " << u.value << ")";
  return o.str();
}

}  // namespace fracsph::solver

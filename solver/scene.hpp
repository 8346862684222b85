#pragma once
// A scene builds only what it needs (particles, walls if any, gravity if any, schedules, stop
// rule) and declares its parameters once. Scenes are registered in scenes/registry.cpp.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "solver/params.hpp"
#include "solver/simulation.hpp"
#include "solver/state.hpp"

namespace fracsph::solver {

class Scene {
 public:
  virtual ~Scene() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  [[nodiscard]] virtual std::string summary() const = 0;
  // The scene's own keys; a key that is also a common key (common_parameters()) overrides
  // the common declaration, e.g. with another default end time.
  [[nodiscard]] virtual std::vector<ParamDecl> parameters() const = 0;
  // Checks between keys a declaration's range cannot state (e.g. a bound that depends on the
  // lattice spacing): each error names its key and the allowed range. run_scene refuses a spec
  // with any (InvalidParameters), and a study checks every job with it before writing anything.
  [[nodiscard]] virtual std::vector<ParamError> check(const Params&) const { return {}; }
  // Creates particles and the domain, sets scene-specific model constants.
  virtual void build(const Params& prm, SimulationState& s) const = 0;
  // Called before every step: set-up damping, ramps of gravity and s_fs. Must depend only on
  // the state (time, scene_state), so that a restarted run does exactly what a continuous one does.
  virtual void update_schedules(const Params& prm, SimulationState& s) const = 0;
  [[nodiscard]] virtual std::vector<std::string> sample_columns() const = 0;
  // Appends the scene's quantities (in sample_columns() order) to a series row.
  virtual void sample(const Params& prm, const SimulationState& s, std::vector<double>& row) const = 0;
  // The scene's own stop rule (e.g. equilibrium reached): a reason, or nothing to go on.
  [[nodiscard]] virtual std::optional<std::string> stop_reason(const Params&, const SimulationState&) const {
    return std::nullopt;
  }
  // From when on the schedules are constant (no damping, no ramp), so the energy budget must
  // balance: the window of the energy drift (energy.hpp). Infinity when it never holds.
  // From the parameters alone (the earliest it can be, for checks of stop.end_time before a
  // run), and in a run (energy_window_start), where a scene whose set-up ends at a time it
  // decides while running (a drop on a wall waits until it has settled) reads it from the state.
  [[nodiscard]] virtual double energy_conserved_from(const Params& prm) const;
  // Start of the window of the non-affine displacement (nonaffine.hpp), which runs to the end:
  // the end of the set-up. Default: energy_conserved_from, or relax.time where that never holds.
  [[nodiscard]] virtual double nonaffine_window_from(const Params& prm) const;
  [[nodiscard]] virtual double energy_window_start(const Params& prm, const SimulationState&) const {
    return energy_conserved_from(prm);
  }
  // Final measurements into the result.
  virtual void finish(const Params& prm, const SimulationState& s, RunResult& out) const = 0;

  // The set-up stage (simulation.hpp: setup_stage; the campaign runs one set-up job for every
  // distinct set-up and starts its dependants from its output). The keys the set-up never reads:
  // a run reaches setup_done() in the very same state whatever their values. Every other key is
  // a set-up key. Empty (the default): the scene has no set-up stage.
  [[nodiscard]] virtual std::vector<std::string> after_setup_keys(const Params&) const { return {}; }
  // True from the first state (checked before each step) that lies after the set-up.
  [[nodiscard]] virtual bool setup_done(const Params&, const SimulationState&) const { return false; }
  // What a set-up job reports (its run ends where the set-up does).
  virtual void finish_setup(const Params&, const SimulationState&, RunResult&) const {}
};

// Keys every scene accepts: threads, cfl, fluid.*, stop.*, relax.*, output.*, snapshots.*.
std::vector<ParamDecl> common_parameters();

// The registry: every scene, in one place.
const std::vector<const Scene*>& scene_registry();
const Scene* find_scene(const std::string& name);

// Fills the simple-cubic lattice sites of spacing Δ inside a sphere of radius R around c.
// Refuses, naming key, a periodic length (h) too short for the model's neighbour lists: at least
// 2 (range + skin), range = h, or fluid.far_range under long_range cohesion (neighbors.cpp).
void require_periodic_length(const Params& prm, const std::string& key, double length);

// How strongly a wall of strength s_fs attracts the liquid, relative to the liquid itself (1 =
// alike; Young–Dupré cos θ ≈ 2 w − 1): s_fs/s_ff under the pairwise force, the long_range
// cohesion's wall weight otherwise.
double wall_attraction_ratio(const Params& prm, double s_fs);
// The long_range cohesion's map from s_fs to its wall weight w (FarAttraction::weight_at), from
// the fluid.far_wall_* keys: the one place both the run and the checks above read it.
void set_wall_weight_map(const Params& prm, FarAttraction& a);

// The wall core's D (wall_core.hpp: wall_core_strength) on a scene's walls, from the long_range
// attraction's weight at wall.s_fs (or a fixed fluid.far_wall_weight); 0 for a scene without
// walls, another cohesion, a weight up to fluid.wall_core_onset, or fluid.wall_core 0.
double scene_wall_core_strength(const Params& prm);
bool wall_core_acts(const Params& prm);  // D > 0

// The lattice spacing Δ = n^(-1/3) of fluid.number_density n, and the particle mass
// m = fluid.density / n (physics version 11: 39.2 / 20; 1 before): the solver's sums are per unit
// particle mass (configure_model rescales the model's constants), and every stress, density and
// energy it reports is multiplied by m (the helpers below, the series' common columns).
double lattice_spacing(const Params& prm);
double particle_mass(const Params& prm);

// Checks of the common keys that no single declaration can make (run before the scene's own
// check): the wall core's range within the kernel's support h, where its force's list ends.
std::vector<ParamError> check_common_params(const Params& prm);

void add_lattice_sphere(Particles& p, double radius, double spacing, const double centre[3]);

// The measures of diagnostics.hpp on the state's liquid: the pressure and pair forces (main list)
// plus the long-range attraction (far list; nothing when it is off), fluid pairs only.
double liquid_virial_pressure(const SimulationState& s, const std::array<double, 3>& centre, double r_virial);
double liquid_plane_normal_stress(const SimulationState& s, const std::array<double, 3>& centre, double r_disk,
                                  int axis = 2);
// The first two in physical units (× the particle mass); the profile adds W_aa per unit particle
// mass to BINS (its caller multiplies by the mass, with the kinetic part it adds).
void add_liquid_virial_profile(const SimulationState& s, int axis, double lo, double width,
                               std::vector<std::array<double, 3>>& bins);

// Uniform in [−1, 1) from a counter-based hash (splitmix64) of seed, lattice site and axis: a
// lattice's jitter that is the same for any thread count, platform or restart. Inline: defined
// out of line, it gave shear_wave's lattice other last bits (measured; the compiler contracts the
// jitter's arithmetic with its caller's differently across a call).
inline double lattice_jitter(std::uint64_t seed, std::uint64_t site, int axis) {
  std::uint64_t z =
      (seed * 0x9E3779B97F4A7C15ull) ^ (site * 3 + static_cast<std::uint64_t>(axis) + 1) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
}

// Mean and standard error of column `col` over rows with time ≥ t_from, the error from
// block averages (5 blocks) because consecutive samples are correlated. Non-finite samples (an
// estimate that could not be made) are left out; no sample at all gives a NaN mean.
struct WindowStats {
  double mean = 0.0, stderr_ = 0.0;
  std::size_t count = 0;
};
WindowStats window_stats(const TimeSeries& series, const std::string& col, double t_from);

// Mean of the finite samples of `col` with t0 ≤ time ≤ t1; NaN if there are none.
double window_mean(const TimeSeries& series, const std::string& col, double t0, double t1);

}  // namespace fracsph::solver

// Neighbour entries per second (N × mean neighbours within h × steps / seconds) for the density
// pass, the force pass and a whole step, on a cube of liquid at the lattice spacing of
// physics.md with a small random displacement (as after thermal motion).
// Run: build/bench/bench_step --benchmark_format=json
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "solver/forces.hpp"
#include "solver/integrator.hpp"
#include "solver/neighbors.hpp"
#include "solver/state.hpp"

using namespace fracsph::solver;

namespace {

void liquid_cube(SimulationState& s, long side, int threads) {
  const double d = std::cbrt(1.0 / 39.2);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> jitter(-0.05 * d, 0.05 * d);
  for (long i = 0; i < side; ++i)
    for (long j = 0; j < side; ++j)
      for (long k = 0; k < side; ++k) s.particles.add(ParticleKind::Fluid, i * d + jitter(rng), j * d + jitter(rng), k * d + jitter(rng));
  s.threads = threads;
  s.time_step.spacing = d;
  rebuild_neighbor_list(s.particles, s.neighbors, threads);
  evaluate_forces(s, 0.0);
  s.dt = choose_time_step(s).dt;
}

double mean_neighbours_within_h(const SimulationState& s) {
  const Particles& p = s.particles;
  std::uint64_t count = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (auto k = s.neighbors.begin(i); k < s.neighbors.end(i); ++k) {
      const auto j = s.neighbors.index[k];
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      count += dx * dx + dy * dy + dz * dz < 1.0;
    }
  return static_cast<double>(count) / static_cast<double>(p.size());
}

long side_for(long particles) { return std::lround(std::cbrt(static_cast<double>(particles))); }

void report(benchmark::State& state, const SimulationState& s) {
  const double n = static_cast<double>(s.particles.size());
  const double nb = mean_neighbours_within_h(s);
  state.counters["particles"] = n;
  state.counters["neighbours_within_h"] = nb;
  state.counters["neighbour_entries_per_s"] =
      benchmark::Counter(n * nb * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_DensityPass(benchmark::State& state) {
  SimulationState s;
  liquid_cube(s, side_for(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    compute_density(s.particles, s.neighbors, s.model.eos, s.threads);
    benchmark::DoNotOptimize(s.particles.rho.data());
  }
  report(state, s);
}

void BM_ForcePass(benchmark::State& state) {
  SimulationState s;
  liquid_cube(s, side_for(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    compute_accelerations(s.particles, s.neighbors, s.model, s.threads);
    benchmark::DoNotOptimize(s.particles.ax.data());
  }
  report(state, s);
}

// Whole step: kick, drift, neighbour upkeep, density pass, force pass, kick, time step.
void BM_WholeStep(benchmark::State& state) {
  SimulationState s;
  liquid_cube(s, side_for(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    advance(s);
    s.dt = choose_time_step(s).dt;
  }
  report(state, s);
  state.counters["neighbour_builds"] = static_cast<double>(s.neighbors.builds);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (long n : {10648L, 97336L})
    for (long t : {1L, 2L}) b->Args({n, t});
  b->ArgNames({"particles", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_DensityPass)->Apply(sizes);
BENCHMARK(BM_ForcePass)->Apply(sizes);
BENCHMARK(BM_WholeStep)->Apply(sizes);

BENCHMARK_MAIN();

// Neighbour entries per second (N × mean neighbours within h × steps / seconds, a step counted
// once however many passes it makes) for the density pass, the force pass and a whole step.
//
// Two liquids, both at the lattice spacing of physics.md (0.2944, ρ = 39.2, h = 1):
//  - periodic: the case ../shared/notes/lammps-baseline.md ran in LAMMPS: a simple-cubic lattice
//    in a periodic box with random velocities of 0.05 rms per component (zero total momentum), so
//    particles move and the lists are rebuilt as they would be in a run; ~165 neighbours within h.
//    BM_DensityPass, BM_ForcePass and BM_WholeStep: args <particles>/<threads>.
//  - cube: a free cube with a 5% jitter (the old benchmark), for the scaling series
//    BM_WholeStepCube/<particles> over 10³…10⁶ (its faces lower the neighbour count of small
//    cubes, so it reports the cost per particle-step and per neighbour entry).
// Counters: neighbour_entries_per_s (rate), ns_per_particle_step, ns_per_entry, neighbours_within_h,
// neighbour_builds (during the timed steps), bytes_per_particle (particle store + lists + scratch).
// Run: build/bench/bench_step --benchmark_format=json
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include "solver/far_attraction.hpp"
#include "solver/forces.hpp"
#include "solver/integrator.hpp"
#include "solver/neighbors.hpp"
#include "solver/simulation.hpp"
#include "solver/state.hpp"
#include "solver/stepping.hpp"
#include "solver/version.hpp"

using namespace fracsph::solver;

namespace {

const double kSpacing = std::cbrt(1.0 / 39.2);

void finish_setup(SimulationState& s, int threads, double spacing = kSpacing) {
  s.threads = threads;
  s.time_step.spacing = spacing;
  rebuild_neighbor_list(s.particles, s.neighbors, threads);
  evaluate_forces(s, 0.0);
  s.dt = choose_time_step(s).dt;
  // Warm-up: moves the particles off the lattice (a perfect lattice makes every branch of a
  // pair loop predictable and flatters branchy code) and through the first list rebuilds.
  for (int k = 0; k < 10; ++k) {
    advance(s);
    s.dt = choose_time_step(s).dt;
  }
}

void liquid_cube(SimulationState& s, long side, int threads) {
  const double d = kSpacing;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> jitter(-0.05 * d, 0.05 * d);
  for (long i = 0; i < side; ++i)
    for (long j = 0; j < side; ++j)
      for (long k = 0; k < side; ++k) s.particles.add(ParticleKind::Fluid, i * d + jitter(rng), j * d + jitter(rng), k * d + jitter(rng));
  finish_setup(s, threads);
}

// SPACING: the lattice's (the default state's 39.2 per h³ unless a configured liquid gives its own).
void periodic_liquid(SimulationState& s, long side, int threads, double spacing = kSpacing) {
  const double d = spacing, len = static_cast<double>(side) * d;
  for (long i = 0; i < side; ++i)
    for (long j = 0; j < side; ++j)
      for (long k = 0; k < side; ++k) s.particles.add(ParticleKind::Fluid, (i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d);
  for (int a = 0; a < 3; ++a) s.neighbors.box.set(a, 0.0, len);
  Particles& p = s.particles;
  std::mt19937_64 rng(4928459);
  std::normal_distribution<double> v(0.0, 0.05);
  double m[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx[i] = v(rng);
    p.vy[i] = v(rng);
    p.vz[i] = v(rng);
    m[0] += p.vx[i];
    m[1] += p.vy[i];
    m[2] += p.vz[i];
  }
  const double inv_n = 1.0 / static_cast<double>(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx[i] -= m[0] * inv_n;
    p.vy[i] -= m[1] * inv_n;
    p.vz[i] -= m[2] * inv_n;
  }
  finish_setup(s, threads, d);
}

double mean_neighbours_within_h(const SimulationState& s) {
  const Particles& p = s.particles;
  std::uint64_t count = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (auto k = s.neighbors.begin(i); k < s.neighbors.end(i); ++k) {
      const auto j = s.neighbors.index[k];
      double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      s.neighbors.box.nearest_image(dx, dy, dz);
      count += dx * dx + dy * dy + dz * dz < 1.0;
    }
  return static_cast<double>(count) / static_cast<double>(p.size());
}

// Memory held per particle: every registered field, the lists (offsets + index), the packed
// scratch of the pair loops, the within-h lists and the build scratch (list buffers of threads other than the first).
double bytes_per_particle(const SimulationState& s) {
  const Particles& p = s.particles;
  double bytes = 0.0;
  for (const auto& f : p.fields())
    std::visit([&](auto* v) { bytes += static_cast<double>(v->capacity() * sizeof((*v)[0])); }, f.data);
  const NeighborList& nl = s.neighbors;
  bytes += static_cast<double>(nl.offsets.capacity() * sizeof(nl.offsets[0]) + nl.index.capacity() * sizeof(nl.index[0]) +
                               nl.packed.capacity() * sizeof(nl.packed[0]) +
                               nl.scratch.counts.capacity() * sizeof(std::uint32_t) +
                               (nl.within.capacity() + nl.within_count.capacity()) * sizeof(std::uint32_t));
  for (const auto& buf : nl.scratch.per_thread) bytes += static_cast<double>(buf.capacity() * sizeof(std::uint32_t));
  return bytes / static_cast<double>(p.size());
}

long side_for(long particles) { return std::lround(std::cbrt(static_cast<double>(particles))); }

void report(benchmark::State& state, const SimulationState& s) {
  const double n = static_cast<double>(s.particles.size());
  const double nb = mean_neighbours_within_h(s);
  const double iters = static_cast<double>(state.iterations());
  state.counters["particles"] = n;
  state.counters["neighbours_within_h"] = nb;
  state.counters["neighbour_entries_per_s"] = benchmark::Counter(n * nb * iters, benchmark::Counter::kIsRate);
  // kIsRate | kInvert: seconds / value, scaled to nanoseconds.
  state.counters["ns_per_particle_step"] =
      benchmark::Counter(n * iters * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns_per_entry"] =
      benchmark::Counter(n * nb * iters * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["bytes_per_particle"] = bytes_per_particle(s);
}

// The arithmetic a half neighbour list would keep (issue 15), without what it would add: each
// candidate list cut to its j > i entries (the pairs a half list holds), then the same passes.
// The results are not the physics (each pair counted once, on one side); the time is a lower
// bound on a half-list pass, whose scattered writes a[j] −= f_ij and deterministic reduction come
// on top. Compare with BM_DensityPass / BM_ForcePass of the same size and threads.
void keep_upper_half(SimulationState& s) {
  NeighborList& nl = s.neighbors;
  const std::size_t n = s.particles.size();
  std::vector<std::uint64_t> off(n + 1, 0);
  std::vector<std::uint32_t> idx;
  idx.reserve(nl.offsets[n] / 2 + 64);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint64_t k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k)
      if (nl.index[k] > i) idx.push_back(nl.index[k]);
    off[i + 1] = idx.size();
  }
  idx.resize(idx.size() + kPairLanes, 0u);  // the padding the pair loops may read
  nl.offsets = std::move(off);
  nl.index = std::move(idx);
  nl.within.assign(nl.index.size(), 0u);
  compute_density(s.particles, nl, s.model.eos, s.threads);  // the within-h lists of the half
}

// The density pass alone, over the full lists or (HALF) their j > i halves.
void density_pass(benchmark::State& state, bool half) {
  SimulationState s;
  periodic_liquid(s, side_for(state.range(0)), static_cast<int>(state.range(1)));
  if (half) keep_upper_half(s);
  for (auto _ : state) {
    compute_density(s.particles, s.neighbors, s.model.eos, s.threads);
    benchmark::DoNotOptimize(s.particles.rho.data());
  }
  report(state, s);
}

// The force pass alone, likewise.
void force_pass(benchmark::State& state, bool half) {
  SimulationState s;
  periodic_liquid(s, side_for(state.range(0)), static_cast<int>(state.range(1)));
  if (half) keep_upper_half(s);
  for (auto _ : state) {
    compute_accelerations(s.particles, s.neighbors, s.model, s.threads);
    benchmark::DoNotOptimize(s.particles.ax.data());
  }
  report(state, s);
}

void BM_DensityPass(benchmark::State& state) { density_pass(state, false); }
void BM_ForcePass(benchmark::State& state) { force_pass(state, false); }
void BM_DensityPassHalfArithmetic(benchmark::State& state) { density_pass(state, true); }
void BM_ForcePassHalfArithmetic(benchmark::State& state) { force_pass(state, true); }

// What a half list adds to that: for each listed pair j > i, j's position read and a[j] −= f
// written back (three scattered read-modify-writes per pair, lanes of 8 as the passes walk them;
// the 8 j of one chunk are distinct, so the lanes do not collide), with a trivial f. Serial, in i
// order: the order a deterministic half list would keep. Its time plus BM_ForcePassHalfArithmetic's
// bounds a half-list force pass from above (both read the positions).
void BM_HalfListScatter(benchmark::State& state) {
  SimulationState s;
  periodic_liquid(s, side_for(state.range(0)), 1);
  keep_upper_half(s);
  const NeighborList& nl = s.neighbors;
  const std::size_t n = s.particles.size();
  std::vector<double> ax(n, 0.0), ay(n, 0.0), az(n, 0.0);
  const PackedParticle* __restrict q = nl.packed.data();
  const std::uint32_t* __restrict idx = nl.within.data();
  double* __restrict px = ax.data();
  double* __restrict py = ay.data();
  double* __restrict pz = az.data();
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      const double xi = q[i].x, yi = q[i].y, zi = q[i].z;
      const std::uint64_t b = nl.offsets[i], e = b + nl.within_count[i];
      double fx = 0.0, fy = 0.0, fz = 0.0;
#pragma omp simd reduction(+ : fx, fy, fz)
      for (std::uint64_t k = b; k < e; ++k) {
        const std::uint32_t j = idx[k];
        const double dx = xi - q[j].x, dy = yi - q[j].y, dz = zi - q[j].z;
        fx += dx;
        fy += dy;
        fz += dz;
        px[j] -= dx;
        py[j] -= dy;
        pz[j] -= dz;
      }
      px[i] += fx;
      py[i] += fy;
      pz[i] += fz;
    }
    benchmark::DoNotOptimize(px);
  }
  report(state, s);
}

// Neighbour upkeep alone: x_ref := x, reorder by cell, the lists (what a step pays when due).
void BM_NeighbourBuild(benchmark::State& state) {
  SimulationState s;
  periodic_liquid(s, side_for(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    rebuild_neighbor_list(s.particles, s.neighbors, s.threads);
    benchmark::DoNotOptimize(s.neighbors.index.data());
  }
  report(state, s);
}

// Whole step: kick, drift, neighbour upkeep (staleness check, rebuilds with reordering when
// due), density pass, force pass, kick, time-step choice.
void whole_step(benchmark::State& state, SimulationState& s) {
  const std::uint64_t builds0 = s.neighbors.builds;
  for (auto _ : state) {
    advance(s);
    s.dt = choose_time_step(s).dt;
  }
  report(state, s);
  state.counters["neighbour_builds"] = static_cast<double>(s.neighbors.builds - builds0);
}

void BM_WholeStep(benchmark::State& state) {
  SimulationState s;
  periodic_liquid(s, side_for(state.range(0)), static_cast<int>(state.range(1)));
  whole_step(state, s);
}

// The same at the Verlet skin of the LAMMPS inputs in compare-lammps.sh (`neighbor 0.1 bin`):
// the like-for-like comparison with the peer. A thinner skin means fewer candidates per pass and
// more frequent rebuilds; fracsph's default (neighbors.skin = 0.2) is BM_WholeStep.
void BM_WholeStepPeerSkin(benchmark::State& state) {
  SimulationState s;
  s.neighbors.skin = 0.1;
  periodic_liquid(s, side_for(state.range(0)), static_cast<int>(state.range(1)));
  whole_step(state, s);
}

void BM_WholeStepCube(benchmark::State& state) {
  SimulationState s;
  liquid_cube(s, side_for(state.range(0)), 1);
  whole_step(state, s);
}

SceneSpec sliding_drop_spec();

// The liquid of BM_SlidingDropStep's drop (its scene's keys resolved: today's default liquid at the
// drop's μ = 0.03; physics version 5: cohesion long_range, the attraction of range H = 2 h with the
// many-body repulsion fluid.far_repulsion, on its own list; far_attraction.cpp,
// docs/liquid-model.md), on the periodic lattice: the reference the drop's cost is compared with.
void long_range_liquid(SimulationState& s, long side, int threads) {
  const SceneSpec drop = sliding_drop_spec();
  Params prm;
  if (const auto errors = resolve_params(scene_parameters(drop.scene), drop.values, prm); !errors.empty())
    throw std::runtime_error("the sliding drop's liquid: " + errors.front().message);
  configure_model(prm, s);
  if (s.model.cohesion.kind != CohesionKind::LongRange || !s.far_attraction.on())
    throw std::runtime_error("the default liquid is no longer long_range: BM_WholeStepLongRange needs a look");
  // At the liquid's own number density (physics version 11: 20 per h³, not the default state's 39.2).
  periodic_liquid(s, side, threads, s.time_step.spacing);
}

// The attraction pass alone (its list built, positions packed by the pass itself).
void BM_FarAttractionPass(benchmark::State& state) {
  SimulationState s;
  long_range_liquid(s, side_for(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    add_far_attraction(s.particles, s.far_neighbors, s.far_attraction, s.threads);
    benchmark::DoNotOptimize(s.particles.ax.data());
  }
  report(state, s);
  state.counters["far_candidates_per_particle"] =
      static_cast<double>(s.far_neighbors.offsets.back()) / static_cast<double>(s.particles.size());
}

void BM_WholeStepLongRange(benchmark::State& state) {
  SimulationState s;
  long_range_liquid(s, side_for(state.range(0)), static_cast<int>(state.range(1)));
  whole_step(state, s);
}

// A drop of the Fig. 5 study sliding down its wall (studies/fig5-sliding-drops.yaml at Bo = 0.42,
// alpha = 30 deg, s_fs = 0.03; R = 2 h, one thread): the campaign's own job. Its state is the
// checkpoint of a run of that scene to t = 2500 (written every 1000 steps: the last one before
// t = 2500, ~1950 time units after gravity was fully on), made once and kept beside this executable
// (sliding-drop-vN.h5, N the physics version; a text file beside it says how steady the drop
// was there). Counters as for the liquids, over the fluid particles (the rows of the passes):
// ns_per_entry per fluid neighbour within h (fluid and wall); its ratio to
// BM_WholeStepLongRange's (the same liquid, periodic) is what bench/README.md reports.
SceneSpec sliding_drop_spec() {
  return SceneSpec{"inclined_wall",
                   {{"droplet_radius_h", 2.0},
                    {"fluid.s_ff", 0.05},
                    {"fluid.viscosity", 0.03},
                    {"wall.velocity_model", std::string("zero")},
                    {"bond", 0.42},
                    {"inclination_deg", 30.0},
                    {"wall.s_fs", 0.03},
                    {"stop.terminal_velocity_rel_tol", 0.0},
                    {"stop.end_time", 2500.0},
                    {"threads", 1.0}}};
}

std::string sliding_drop_checkpoint() {
  const auto dir = std::filesystem::read_symlink("/proc/self/exe").parent_path();
  const std::string path = (dir / ("sliding-drop-v" + std::to_string(fracsph::physics_version) + ".h5")).string();
  if (std::filesystem::exists(path)) return path;
  RunOptions opt;
  opt.checkpoint_path = path + ".part";
  opt.checkpoint_every_steps = 1000;
  const RunResult r = run_scene(sliding_drop_spec(), opt);
  if (r.status != "ok")
    throw std::runtime_error("the sliding drop for BM_SlidingDropStep: " + r.status + " " + r.reason);
  std::ofstream(path + ".txt") << "velocity_last " << r.scalars.at("velocity_last") << "\nvelocity_terminal "
                               << (r.scalars.count("velocity_terminal") ? r.scalars.at("velocity_terminal") : 0.0)
                               << "\nsimulated_time " << r.scalars.at("simulated_time") << "\nsteps "
                               << r.scalars.at("steps") << "\n";
  std::filesystem::rename(opt.checkpoint_path, path);
  return path;
}

void BM_SlidingDropStep(benchmark::State& state) {
  SteppedRun run(sliding_drop_spec(), sliding_drop_checkpoint());
  for (int k = 0; k < 10; ++k) run.step();  // past the restart's first list rebuild
  const SimulationState& s = run.state();
  const std::uint64_t builds0 = s.neighbors.builds;
  const long steps0 = s.step;
  for (auto _ : state) run.step();
  const Particles& p = s.particles;
  std::uint64_t within = 0;
  for (std::size_t i = 0; i < p.n_fluid(); ++i) {
    for (auto k = s.neighbors.begin(i); k < s.neighbors.end(i); ++k) {
      const auto j = s.neighbors.index[k];
      double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      s.neighbors.box.nearest_image(dx, dy, dz);
      within += dx * dx + dy * dy + dz * dz < 1.0;
    }
  }
  const double n = static_cast<double>(p.n_fluid()), iters = static_cast<double>(state.iterations());
  state.counters["fluid_particles"] = n;
  state.counters["wall_particles"] = static_cast<double>(p.n_wall());
  state.counters["neighbours_within_h"] = static_cast<double>(within) / n;
  state.counters["neighbour_entries_per_s"] =
      benchmark::Counter(static_cast<double>(within) * iters, benchmark::Counter::kIsRate);
  state.counters["ns_per_entry"] = benchmark::Counter(static_cast<double>(within) * iters * 1e-9,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns_per_particle_step"] =
      benchmark::Counter(n * iters * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["neighbour_builds"] = static_cast<double>(s.neighbors.builds - builds0);
  state.counters["steps_per_build"] =
      s.neighbors.builds > builds0
          ? static_cast<double>(s.step - steps0) / static_cast<double>(s.neighbors.builds - builds0)
          : 0.0;
}

void sizes(benchmark::internal::Benchmark* b) {
  for (long n : {10648L, 97336L})
    for (long t : {1L, 2L}) b->Args({n, t});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_DensityPass)->Apply(sizes);
BENCHMARK(BM_ForcePass)->Apply(sizes);
BENCHMARK(BM_DensityPassHalfArithmetic)->Apply(sizes);
BENCHMARK(BM_ForcePassHalfArithmetic)->Apply(sizes);
BENCHMARK(BM_HalfListScatter)->Arg(10648)->Arg(97336)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NeighbourBuild)->Apply(sizes);
BENCHMARK(BM_WholeStep)->Apply(sizes);
BENCHMARK(BM_WholeStepPeerSkin)->Apply(sizes);
BENCHMARK(BM_FarAttractionPass)->Apply(sizes);
BENCHMARK(BM_WholeStepLongRange)->Apply(sizes);
// 10⁶ particles: ~1.5 GB and seconds per step; a few steps suffice.
BENCHMARK(BM_WholeStep)->Args({1000000, 1})->Args({1000000, 2})->Iterations(5)->Unit(benchmark::kMillisecond)->UseRealTime();
// Scaling series, one thread: cost per particle-step and per entry from 10³ to 10⁶.
BENCHMARK(BM_WholeStepCube)->Arg(1000)->Arg(10648)->Arg(97336)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WholeStepCube)->Arg(1000000)->Iterations(5)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK(BM_SlidingDropStep)->Unit(benchmark::kMillisecond)->UseRealTime();
// The periodic liquid at about the drop's size (15³; the smallest box the attraction's range allows).
BENCHMARK(BM_WholeStepLongRange)->Args({3375, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();

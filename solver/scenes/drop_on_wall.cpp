#include "solver/scenes/drop_on_wall.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include "solver/height_map.hpp"
#include "solver/kernel.hpp"
#include "solver/rough_surface.hpp"
#include "solver/scene.hpp"

namespace fracsph::solver {

std::vector<ParamDecl> drop_on_wall_parameters() {
  using D = ParamDecl;
  return {
      D::real("droplet_radius_h", 2.0, 0.5, 20.0, "initial drop radius in h (gravity_mode by_g)"),
      D::choice("initial.shape", "sphere", {"sphere", "cap"},
                "the drop at t = 0: a lattice sphere of the drop's radius, its lowest layer one spacing above the "
                "wall's top layer, or a spherical cap of the same volume at initial.contact_angle_deg, its base on "
                "the wall's surface (issue 16: a cap steeper than the static angle advances to it, a flatter one "
                "recedes, so two caps bracket it from both sides; start it with ramp.s_fs_time 0, or the cap beads "
                "up on the weak wall of the ramp's start)"),
      D::real("initial.contact_angle_deg", 90.0, 15.0, 165.0, "initial.shape cap: the cap's contact angle in degrees"),
      D::real("bond", 0.5, 0.0, 20.0, "Bond number Bo = rho g V^(2/3) / sigma, eq. (8)"),
      D::choice("gravity_mode", "by_g", {"by_g", "by_radius"},
                "by_g: g from Bo at the given radius; by_radius: radius from Bo at the given g (paper Sec. IV)"),
      D::real("gravity", 1.139e-4, 1e-8, 1.0, "|g| for gravity_mode by_radius (the paper's 0.0001139)"),
      D::real("fluid.surface_tension", 0.2482, 0.01, 10.0,
              "measured sigma used to turn Bo into g and v into Ca: the default liquid's sigma on a planar film "
              "(liquid_slab, Kirkwood-Buff; physics version 11, fluid.far_attraction 0.0079282 at 20 particles per "
              "h^3, linear EOS: 0.2482; versions 7-10, 0.0022 at 39.2, vdW EOS: 0.2505; "
              "reports/calibration-surface-tension). Versions 5-6 "
              "held 0.258 from eq. (6)-(7), whose sphere R - h "
              "still holds the long_range liquid's surface zone, for a liquid whose planar sigma was 0.110"),
      D::real("wall.s_fs", 0.03, 0.0, 1.0,
              "fluid-solid strength s_fs: of the pairwise force, eq. (3), or (long_range) the wall weight "
              "w from it (fluid.far_wall_s_ref, fluid.far_wall_s_knee, fluid.far_wall_knee_slope)"),
      D::integer("wall.layers", 4, 1, 40,
                 "wall thickness in lattice layers (4 layers = 1.10 h >= support at fluid.number_density 20; physics "
                 "versions up to 10: 5 layers at 39.2, 1.18 h)"),
      D::real("wall.jitter", 0.0, 0.0, 0.2,
              "random displacement of each wall site, per axis, uniform in +-jitter lattice spacings (a seeded "
              "hash, wall.jitter_seed): an amorphous wall instead of the cubic lattice (issue 13: the wall's "
              "share in the contact line's friction and hysteresis, studies/wall-jitter-*.yaml); the wall's mean "
              "surface stays where it was; 0 = the lattice, physics version 11's wall. At most 0.2: at 0.25 wall "
              "sites come so close that their density leaves the EOS's range at the first step"),
      D::integer("wall.jitter_seed", 1, 0, 2147483647, "seed of wall.jitter's displacements"),
      D::choice("wall.surface", "flat", {"flat", "self_affine", "height_map"},
                "the wall's top: flat, a Gaussian self-affine surface (solver/rough_surface.hpp), periodic on "
                "the wall, or a surface from a file (wall.height_map); wall.layers thick under it"),
      D::file("wall.height_map",
              "height_map: a CSV grid of surface heights, one row per y, the values of a row along the slope, in "
              "the file's length unit ('#' lines are comments), or an HDF5 file with the same grid as a 2-D "
              "dataset (its only one, or the one named height); periodic on its box"),
      D::real("wall.height_map_spacing", 0.5, 1e-6, 1e6, "height_map: the grid's cell size in the file's length unit"),
      D::real("wall.height_map_unit_h", 1.0, 1e-6, 1e6,
              "height_map: one length unit of the file (its heights and spacing) in h: 1 for a map in h, h per mm "
              "for a map in mm"),
      D::real("wall.roughness_rms_h", 0.6, 0.0, 20.0,
              "self_affine: RMS height of the surface in h (at least the lattice spacing, to show on the lattice)"),
      D::real("wall.hurst", 0.8, 0.05, 1.0, "self_affine: Hurst exponent H (rock fractures: about 0.8)"),
      D::real("wall.rolloff_h", 8.0, 4.0, 1e4,
              "self_affine: roll-off wavelength in h, above which the spectrum is flat (the roughness's "
              "wavelengths well above h)"),
      D::integer("wall.roughness_seed", 1, 0, 2147483647, "self_affine: seed of the surface's random phases"),
      D::real("wall.margin_h", 3.0, 0.0, 100.0, "footprint beyond the base radius the drop is expected to reach"),
      D::real("wall.half_width_h", 0.0, 0.0, 1000.0,
              "half the wall's width across the slope in h (a sessile drop's wall: also half its length), "
              "at least the drop's start reach (R, or a cap's base) + h; 0 = automatic: the base the drop is "
              "expected to reach + wall.margin_h. Fix it where drops of one wall start otherwise (initial.*): "
              "a rough wall's relief is drawn on the footprint's grid, so another width is another wall"),
      D::choice("wall.velocity_model", "extrapolated", {"zero", "extrapolated"},
                "wall velocity in the viscous term: extrapolated (Adami 2012, no slip at the wall surface; the "
                "default from physics version 4) or zero (no slip at the particles: a slip of 0.17 h in a "
                "Poiseuille channel)"),
      D::real("ramp.s_fs_time", 100.0, 0.0, 1e6, "s_fs rises linearly from 0 over this time (damped)"),
      D::real("relax.time", 150.0, 0.0, 1e8, "set-up with damping: covers the s_fs ramp"),
      D::real(
          "settle.tolerance", 0.01, 0.0, 1.0,
          "after set-up, the drop settles (damped) until each of its settle columns (result settle_columns: "
          "height and base radius; a fracture's drop: height and wetted areas) drifts by at most this (relative to its "
          "mean) over settle.window; then gravity comes on (sessile_droplet: the measurement begins, gravity "
          "being on already)"),
      D::real("settle.window", 100.0, 1.0, 1e6,
              "time over which the settle columns' drift is measured (a least-squares line and the means of its "
              "thirds): "
              "longer than the drop's oscillation, ~160 at R = 2 h, s_fs = 0.01"),
      D::real("settle.damping", 0.02, 0.0, 10.0,
              "damping rate of the settling phase (after relax.time, until settled): v <- v(1 - rate dt); "
              "undamped, a mu = 0.03 drop oscillates for longer than settle.max_time"),
      D::real("settle.max_time", 600.0, 0.0, 1e8,
              "longest wait after set-up: then gravity comes on (sessile_droplet: the measurement begins) anyway and "
              "settled = 0 is recorded"),
      D::real("ramp.gravity_time", 100.0, 0.0, 1e6,
              "gravity rises linearly over this time once the drop has settled (sessile_droplet: from t = 0, in "
              "the damped set-up)"),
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

double cap_sphere_radius(double volume, double theta) {
  const double c = std::cos(theta);
  return std::cbrt(3.0 * volume / (std::numbers::pi * (1.0 - c) * (1.0 - c) * (2.0 + c)));
}

double cap_base_radius(double volume, double theta) {
  const double rc = cap_sphere_radius(volume, theta);
  return theta >= 0.5 * std::numbers::pi ? rc : rc * std::sin(theta);
}

double start_reach_for(const Params& prm) {
  const double r = drop_radius_for(prm);
  if (prm.choice("initial.shape") != "cap") return r;
  return cap_base_radius(4.0 * std::numbers::pi / 3.0 * r * r * r,
                         prm.real("initial.contact_angle_deg") * std::numbers::pi / 180.0);
}

namespace {

// initial.shape cap: the lattice sites (spacing Δ, on the sphere's lattice: x, y multiples of Δ,
// z = Δ, 2Δ, … above the wall's top layer at 0) inside the sphere of radius R_c whose cap above
// the wall's surface (Δ/2) has VOLUME at angle θ. Each site stands for a cell of Δ³ from its
// z − Δ/2, so the cells fill the cap from the surface up.
void add_lattice_cap(Particles& p, double volume, double theta, double spacing) {
  const double rc = cap_sphere_radius(volume, theta), base = 0.5 * spacing;
  const double zc = base - rc * std::cos(theta);  // the sphere's centre (below the surface when θ < 90°)
  const long n = static_cast<long>(std::ceil(rc / spacing)) + 1;
  const long top = static_cast<long>(std::ceil((zc + rc) / spacing)) + 1;
  for (long i = -n; i <= n; ++i)
    for (long j = -n; j <= n; ++j)
      for (long k = 1; k <= top; ++k) {
        const double x = i * spacing, y = j * spacing, z = k * spacing;
        if (x * x + y * y + (z - zc) * (z - zc) <= rc * rc) p.add(ParticleKind::Fluid, x, y, z);
      }
}
}  // namespace

namespace {
// wall.surface self_affine: the surface on the wall's columns (periodic on the wall), each
// column's top raised to the lattice site nearest the surface (FlatWall::surface() is half a
// spacing above the top site: a column raised by k sites has its surface k spacings up).
struct RoughWall {
  std::vector<long> shift;
  RoughnessStats stats;      // of the surface itself (in h)
  double lattice_rms = 0.0;  // of the columns' tops as built
  double mean_shift = 0.0;
  long highest_under_drop = 0;  // in lattice sites
};
// The surface's heights (h) on the wall's columns, in SelfAffineSurface's order (i * ny + j):
// self_affine generated, or height_map read and sampled at the column centres, less its mean
// there (the mean surface at the flat wall's, as a generated one).
std::vector<double> wall_surface_heights(const Params& prm, const FlatWall& w, long nx, long ny) {
  if (prm.choice("wall.surface") == "self_affine") {
    SelfAffineSpec spec;
    spec.hurst = prm.real("wall.hurst");
    spec.rms = prm.real("wall.roughness_rms_h");
    spec.rolloff = prm.real("wall.rolloff_h");
    spec.seed = static_cast<std::uint64_t>(prm.integer("wall.roughness_seed"));
    return SelfAffineSurface(spec, nx, ny, w.spacing).heights();
  }
  const HeightMap map = read_height_map(prm.file("wall.height_map"));
  const double cell = prm.real("wall.height_map_spacing") * prm.real("wall.height_map_unit_h");
  std::vector<double> h;
  double mean = 0.0;
  for (long i = 0; i < nx; ++i)
    for (long j = 0; j < ny; ++j) {
      // At the columns' own positions: the map's origin under the drop's axis whatever the wall's
      // footprint (a periodic wall holds whole periods, so it stays periodic).
      const double x = w.x0 + (static_cast<double>(i) + 0.5) * w.spacing;
      const double y = w.y0 + (static_cast<double>(j) + 0.5) * w.spacing;
      h.push_back(height_at(map, x / cell, y / cell) * prm.real("wall.height_map_unit_h"));
      mean += h.back() / static_cast<double>(nx * ny);
    }
  for (double& v : h) v -= mean;
  return h;
}

// wall.jitter: every wall site from FIRST on displaced per axis by AMPLITUDE times lattice_jitter
// of its index among them (the walls' build order, the same for any thread count) and the seed,
// x wrapped into the period on a periodic wall. Only the sites move: the mean surface, the
// footprint and the diagnostics' wall_surface stay the lattice's.
void jitter_wall_sites(Particles& p, std::size_t first, double amplitude, std::uint64_t seed, const Periodicity& box) {
  for (std::size_t i = first; i < p.size(); ++i) {
    const auto site = static_cast<std::uint64_t>(i - first);
    p.x[i] = box.wrap(0, p.x[i] + amplitude * lattice_jitter(seed, site, 0));
    p.y[i] += amplitude * lattice_jitter(seed, site, 1);
    p.z[i] += amplitude * lattice_jitter(seed, site, 2);
    p.x_ref[i] = p.x[i];
    p.y_ref[i] = p.y[i];
    p.z_ref[i] = p.z[i];
  }
}

RoughWall rough_wall_relief(const Params& prm, const FlatWall& w, double reach) {
  const double spacing = w.spacing;
  const long nx = std::lround((w.x1 - w.x0) / spacing), ny = std::lround((w.y1 - w.y0) / spacing);
  const std::vector<double> heights = wall_surface_heights(prm, w, nx, ny);
  RoughWall r;
  // The highest column under the drop (within REACH of its axis), which it must start above.
  r.highest_under_drop = std::numeric_limits<long>::min();
  r.stats = roughness_of(heights, nx, ny, spacing);
  std::vector<double> tops;
  for (long i = 0; i < nx; ++i)
    for (long j = 0; j < ny; ++j) {
      r.shift.push_back(std::lround(heights[static_cast<std::size_t>(i * ny + j)] / spacing));
      tops.push_back(static_cast<double>(r.shift.back()) * spacing);
      r.mean_shift += static_cast<double>(r.shift.back()) / static_cast<double>(nx * ny);
      const double x = w.x0 + (static_cast<double>(i) + 0.5) * spacing, y = w.y0 + (static_cast<double>(j) + 0.5) * spacing;
      if (std::abs(x) <= reach && std::abs(y) <= reach) r.highest_under_drop = std::max(r.highest_under_drop, r.shift.back());
    }
  if (r.highest_under_drop == std::numeric_limits<long>::min()) r.highest_under_drop = 0;
  r.lattice_rms = roughness_of(tops, nx, ny, spacing).rms;
  return r;
}
}  // namespace

std::vector<ParamError> drop_on_wall_check(const Params& prm, double periodic_length_x) {
  std::vector<ParamError> errors;
  if (prm.choice("initial.shape") == "cap" && prm.real("ramp.s_fs_time") > 0.0)
    errors.push_back({"ramp.s_fs_time", "'ramp.s_fs_time' " + format_number(prm.real("ramp.s_fs_time")) +
                                            " with initial.shape cap: the cap would bead up on the weak wall of the "
                                            "ramp's start before it reaches the wall's angle; set it to 0 (s_fs "
                                            "from t = 0), or start from initial.shape sphere"});
  if (prm.choice("initial.shape") == "sphere" && prm.real("initial.contact_angle_deg") != 90.0)
    errors.push_back({"initial.contact_angle_deg",
                      "'initial.contact_angle_deg' " + format_number(prm.real("initial.contact_angle_deg")) +
                          " is the angle of a cap start: set initial.shape cap, or leave the key out (a sphere "
                          "start has no angle)"});
  if (prm.choice("wall.surface") == "height_map") {
    const std::string& path = prm.file("wall.height_map");
    if (path.empty()) {
      errors.push_back({"wall.height_map",
                        "'wall.height_map' must name a file (a CSV or HDF5 grid of heights) with "
                        "wall.surface height_map"});
      return errors;
    }
    try {
      const HeightMap map = read_height_map(path);
      const double spacing = lattice_spacing(prm);
      const double period =
          static_cast<double>(map.nx) * prm.real("wall.height_map_spacing") * prm.real("wall.height_map_unit_h");
      if (periodic_length_x > 1e4)
        errors.push_back({"wall.height_map", "'wall.height_map' " + path + ": the wall would be " +
                                                 format_number(periodic_length_x) +
                                                 " h long to hold whole periods of the map (at most 1e4); lower "
                                                 "wall.height_map_spacing or wall.height_map_unit_h"});
      else if (periodic_length_x > 0.0) {
        // The wall as built (whole lattice spacings) must hold whole periods of the map.
        const double len = std::ceil(periodic_length_x / spacing) * spacing, k = std::round(len / period);
        if (k < 1.0 || std::abs(len - k * period) > 0.5 * spacing)
          errors.push_back({"wall.height_map",
                            "'wall.height_map' " + path + ": its period along the slope, " + std::to_string(map.nx) +
                                " values x wall.height_map_spacing x wall.height_map_unit_h = " +
                                format_number(period) + " h, must divide the wall's period " + format_number(len) +
                                " h (wall.length_h, in whole lattice spacings) to within half a spacing; set "
                                "wall.length_h to a whole multiple of it"});
      }
    } catch (const HeightMapError& e) {
      errors.push_back({"wall.height_map", "'wall.height_map': " + std::string(e.what())});
    }
  }
  if (prm.choice("wall.surface") == "self_affine") {
    const double spacing = lattice_spacing(prm), rms = prm.real("wall.roughness_rms_h");
    if (rms < spacing)
      errors.push_back(
          {"wall.roughness_rms_h",
           "'wall.roughness_rms_h' must be at least the lattice spacing " + format_number(spacing) +
               " h (of fluid.number_density) with wall.surface self_affine, up to 20: a smaller relief does "
               "not show on the particle lattice; got " +
               format_number(rms)});
  }
  return errors;
}

void drop_on_wall_wall_results(const SimulationState& s, RunResult& out) {
  const auto it = s.scene_state.find("wall.roughness_ratio");
  if (it == s.scene_state.end()) {
    // A flat wall: fluid_below_wall counts fluid below its surface plane (half a spacing above the
    // top layer), which on wetting walls are mostly particles sitting in the hollows of the top
    // layer itself (z within a few hundredths of h of it); fluid_in_wall those deeper than a
    // quarter spacing below the top layer, inside the wall's body or beyond it.
    const double deep = s.scene_state.at("wall_surface") - 0.75 * s.time_step.spacing;
    std::size_t in_wall = 0;
    for (std::size_t i = 0; i < s.particles.n_fluid(); ++i) in_wall += s.particles.z[i] < deep ? 1 : 0;
    out.scalars["fluid_in_wall"] = static_cast<double>(in_wall);
    out.texts["fluid_in_wall_method"] =
        "fluid particles at the end more than a quarter spacing below the (lower) wall's top layer (fluid_below_wall: "
        "below its surface, half a spacing above that layer, which includes those in the top layer's hollows)";
    return;
  }
  out.scalars["wall_roughness_ratio"] = it->second;
  out.scalars["wall_roughness_rms"] = s.scene_state.at("wall.roughness_rms");
  out.scalars["wall_roughness_rms_lattice"] = s.scene_state.at("wall.roughness_rms_lattice");
  out.texts["wall_roughness_method"] =
      "wall.surface self_affine (solver/rough_surface.hpp) or height_map (solver/height_map.hpp, bilinear, less its "
      "mean): wall_roughness_rms and wall_roughness_ratio (r = true area / projected, central differences) of the "
      "surface sampled on the wall's columns; "
      "wall_roughness_rms_lattice of the columns' tops as built (each at the lattice site nearest the surface)";
}

namespace {
// The upper wall's lowest site of every column, in lattice sites above the lower wall's z_top
// (lower wall: column tops at z_top + lower[c] sites; an empty LOWER is a flat wall).
std::vector<long> upper_wall_bottoms(const UpperWall& u, const FlatWall& w, const std::vector<long>& lower,
                                     double mean_shift) {
  const long nx = std::lround((w.x1 - w.x0) / w.spacing), ny = std::lround((w.y1 - w.y0) / w.spacing);
  // Whole spacings between the surfaces: of a matched copy the gap itself; of a flat wall over a
  // relief the mean relief plus the gap, rounded once.
  const double gap = u.aperture / w.spacing;
  const long flat_bottom = std::lround((lower.empty() ? 0.0 : mean_shift) + gap) + 1;
  std::vector<long> bottom(static_cast<std::size_t>(nx * ny), flat_bottom);
  if (u.matched && !lower.empty())
    for (long i = 0; i < nx; ++i)
      for (long j = 0; j < ny; ++j) {
        const long src = (((i + u.shift_columns) % nx + nx) % nx) * ny + j;
        bottom[static_cast<std::size_t>(i * ny + j)] = lower[static_cast<std::size_t>(src)] + std::lround(gap) + 1;
      }
  return bottom;
}

// The wall's columns a fluid site at U (in column widths from the wall's edge, along one axis)
// is near: on a column boundary (U whole) the two beside it, half a spacing away; over a
// column's centre that column, and its neighbours a spacing away. With each, whether the site is
// within less than a spacing of it along this axis (1) or not (0): a site must keep a whole site
// away, vertically, from a column it is near along both axes (0.71 or 0.5 spacings horizontally),
// and may face the others at the same height.
void touching_columns(double u, std::vector<std::pair<long, long>>& out) {
  out.clear();
  const long r = std::lround(u);
  if (std::abs(u - static_cast<double>(r)) < 0.25) {
    out = {{r - 1, 1}, {r, 1}};
  } else {
    const long c = static_cast<long>(std::floor(u));
    out = {{c, 1}, {c - 1, 0}, {c + 1, 0}};
  }
}

// initial.shape cap on a relief (lower wall: column tops at z_top + TOP[c] sites): each fluid
// site raised, or lowered into a valley, by the sites that keep it where it stands over a flat
// wall, its lowest layer a site above the tops near it (touching_columns); a stack of sites moves
// as one, so the cap keeps its shape over the local surface and its particle count.
void drape_over_relief(Particles& p, const FlatWall& w, const std::vector<long>& top) {
  const long nx = std::lround((w.x1 - w.x0) / w.spacing), ny = std::lround((w.y1 - w.y0) / w.spacing);
  std::vector<std::pair<long, long>> ax, ay;
  for (std::size_t i = 0; i < p.n_fluid(); ++i) {
    touching_columns((p.x[i] - w.x0) / w.spacing, ax);
    touching_columns((p.y[i] - w.y0) / w.spacing, ay);
    long floor = std::numeric_limits<long>::min();  // the lowest site allowed, in sites above z_top
    for (const auto& [a, da] : ax)
      for (const auto& [b, db] : ay)
        if (b >= 0 && b < ny)
          floor = std::max(floor, top[static_cast<std::size_t>(((a % nx + nx) % nx) * ny + b)] + std::min(da, db));
    // Over a flat wall the lowest site allowed is 1, where the cap's lowest layer lies.
    if (floor != std::numeric_limits<long>::min()) p.z[i] += static_cast<double>(floor - 1) * w.spacing;
  }
}

// Fluid sites of the drop closer than one spacing to the upper wall are left out: a site must lie
// at least one spacing below the lowest site of each column whose corner it sits on.
void clip_fluid_below(Particles& p, const FlatWall& w, const std::vector<long>& bottom, const Periodicity& box) {
  const long nx = std::lround((w.x1 - w.x0) / w.spacing), ny = std::lround((w.y1 - w.y0) / w.spacing);
  std::vector<double> kx, ky, kz;
  std::vector<std::pair<long, long>> ax, ay;  // (column, sites it must stay below its bottom)
  for (std::size_t i = 0; i < p.n_fluid(); ++i) {
    touching_columns((box.wrap(0, p.x[i]) - w.x0) / w.spacing, ax);
    touching_columns((p.y[i] - w.y0) / w.spacing, ay);
    long ceiling = std::numeric_limits<long>::max();  // the highest site allowed, in sites above z_top
    for (const auto& [a, da] : ax)
      for (const auto& [b, db] : ay)
        if (b >= 0 && b < ny)
          ceiling =
              std::min(ceiling, bottom[static_cast<std::size_t>(((a % nx + nx) % nx) * ny + b)] - std::min(da, db));
    if (p.z[i] <= w.z_top + static_cast<double>(ceiling) * w.spacing + 1e-9 * w.spacing) {
      kx.push_back(p.x[i]);
      ky.push_back(p.y[i]);
      kz.push_back(p.z[i]);
    }
  }
  p.resize(0);
  p.set_fluid_count(0);
  for (std::size_t i = 0; i < kx.size(); ++i) p.add(ParticleKind::Fluid, kx[i], ky[i], kz[i]);
}
}  // namespace

DropOnWall build_drop_on_wall(const Params& prm, SimulationState& s, double periodic_length_x, const UpperWall* upper) {
  DropOnWall d;
  const double spacing = s.time_step.spacing;
  d.radius = drop_radius_for(prm);
  d.bond = prm.real("bond");
  d.wall.spacing = spacing;
  d.wall.layers = static_cast<int>(prm.integer("wall.layers"));
  d.wall.z_top = 0.0;
  // The drop's lowest lattice layer one spacing above the wall's top layer.
  const double cz = spacing + std::floor(d.radius / spacing) * spacing;
  const bool cap = prm.choice("initial.shape") == "cap";
  const double deg = std::numbers::pi / 180.0, cap_theta = prm.real("initial.contact_angle_deg") * deg;
  if (cap) {
    // The lattice sphere's volume (its sites' cells, Δ³ each), not (4π/3) R³, which its count
    // misses by up to a few per cent: a cap start holds the particles of the sphere start.
    Particles sphere;
    const double origin[3] = {0.0, 0.0, 0.0};
    add_lattice_sphere(sphere, d.radius, spacing, origin);
    add_lattice_cap(s.particles, static_cast<double>(sphere.n_fluid()) * spacing * spacing * spacing, cap_theta,
                    spacing);
  } else {
    const double centre[3] = {0.0, 0.0, cz};
    add_lattice_sphere(s.particles, d.radius, spacing, centre);
  }
  d.volume = static_cast<double>(s.particles.n_fluid()) / prm.real("fluid.number_density");
  // How far the drop reaches over the wall at t = 0: the sphere's radius, or the cap's base.
  const double start_reach = cap ? cap_base_radius(d.volume, cap_theta) : d.radius;
  d.gravity = gravity_for(prm, d.volume);

  // Footprint: as far as the drop can spread. Young–Dupré (physics.md), cos θ ≈ 2 w − 1 with w the
  // wall's attraction relative to the liquid's, less 20° (the long_range liquid spreads further
  // than Young–Dupré on wetting walls: 13° at w = 0.9, where it gives 37°) and no flatter than
  // 10°, gives the base radius; the margin covers the flattening by gravity.
  const double ratio = wall_attraction_ratio(prm, prm.real("wall.s_fs"));
  const double theta = std::max(10.0 * deg, std::acos(std::clamp(2.0 * ratio - 1.0, -1.0, 1.0)) - 20.0 * deg);
  double reach = std::max(cap_base_radius(d.volume, theta), start_reach) + prm.real("wall.margin_h");
  // Between two walls a wetting drop spreads to a disc of about its volume over the gap.
  if (upper)
    reach = std::max(reach, std::sqrt(d.volume / (std::numbers::pi * std::max(upper->aperture, spacing))) +
                                prm.real("wall.margin_h"));
  if (const double width = prm.real("wall.half_width_h"); width > 0.0) {
    if (width < start_reach + kernel_support)
      throw InvalidParameters({ParamError{
          "wall.half_width_h", "'wall.half_width_h' " + format_number(width) + " must be 0 (automatic) or at least " +
                                   format_number(start_reach + kernel_support) + " h, the drop's start reach (" +
                                   format_number(start_reach) + " h) + h, up to 1000"}});
    reach = width;
  }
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
  double lowest = 0.0, surface = d.wall.surface(), lift = 0.0, mean_shift = 0.0;
  std::vector<long> relief;  // the lower wall's column tops in sites (empty: flat)
  if (prm.choice("wall.surface") != "flat") {
    const RoughWall rough = rough_wall_relief(prm, d.wall, start_reach + kernel_support);
    // The sphere clear of the highest column under it (its lowest layer one spacing above); the
    // cap laid on the relief, its base on the wall's surface: each of its stacks of sites raised,
    // or lowered into a valley, to a site above the columns it touches (drape_over_relief), so no
    // pocket of air opens under it.
    lift = std::max(0.0, static_cast<double>(rough.highest_under_drop) * spacing);
    if (cap)
      drape_over_relief(s.particles, d.wall, rough.shift);
    else
      for (std::size_t i = 0; i < s.particles.n_fluid(); ++i) s.particles.z[i] += lift;
    relief = rough.shift;
    mean_shift = rough.mean_shift;
    lowest = static_cast<double>(*std::min_element(rough.shift.begin(), rough.shift.end())) * spacing;
    surface += rough.mean_shift * spacing;
    s.scene_state["wall.roughness_rms"] = rough.stats.rms;
    s.scene_state["wall.roughness_ratio"] = rough.stats.ratio;
    s.scene_state["wall.roughness_rms_lattice"] = rough.lattice_rms;
  }
  std::vector<long> bottoms;  // the upper wall's lowest sites (empty: none)
  if (upper) {
    bottoms = upper_wall_bottoms(*upper, d.wall, relief, mean_shift);
    // The upper wall's lowest site of each column against the lower wall's top of it and of its 4
    // neighbours (periodic along x): at least 2 sites apart, or the walls touch.
    const long nx = std::lround((d.wall.x1 - d.wall.x0) / spacing), ny = std::lround((d.wall.y1 - d.wall.y0) / spacing);
    auto top = [&](long i, long j) {
      return relief.empty() ? 0L : relief[static_cast<std::size_t>(((i % nx + nx) % nx) * ny + j)];
    };
    long narrowest = std::numeric_limits<long>::max();
    for (long i = 0; i < nx; ++i)
      for (long j = 0; j < ny; ++j) {
        long high = std::max({top(i, j), top(i - 1, j), top(i + 1, j)});
        if (j > 0) high = std::max(high, top(i, j - 1));
        if (j + 1 < ny) high = std::max(high, top(i, j + 1));
        narrowest = std::min(narrowest, bottoms[static_cast<std::size_t>(i * ny + j)] - 1 - high);
      }
    if (narrowest < 1)
      throw InvalidParameters({ParamError{
          "fracture.aperture_h", "'fracture.aperture_h' " + format_number(upper->aperture) +
                                     " leaves the walls touching where the relief is highest (local aperture " +
                                     format_number(static_cast<double>(narrowest) * spacing) +
                                     " h); it must be at least one lattice spacing everywhere: raise it, up to 100, "
                                     "or lower wall.roughness_rms_h"}});
    clip_fluid_below(s.particles, d.wall, bottoms, s.neighbors.box);
    if (s.particles.n_fluid() == 0)
      throw InvalidParameters({ParamError{"fracture.aperture_h", "'fracture.aperture_h' leaves no room for the drop"}});
    d.volume = static_cast<double>(s.particles.n_fluid()) / prm.real("fluid.number_density");
    d.gravity = gravity_for(prm, d.volume);
  }
  const std::size_t first_wall = s.particles.size();
  if (relief.empty())
    add_flat_wall(s.particles, d.wall);
  else
    add_wall_with_relief(s.particles, d.wall, relief);
  double ceiling = 0.0;
  if (upper) {
    // The relief negated, built as a lower wall, then mirrored: a column's top site (z_top − b
    // sites) goes to its lowest site z_top + b sites, its deeper sites above it.
    const std::size_t first = s.particles.size();
    std::vector<long> negated(bottoms.size());
    double mean_bottom = 0.0;
    for (std::size_t c = 0; c < bottoms.size(); ++c) {
      negated[c] = -bottoms[c];
      mean_bottom += static_cast<double>(bottoms[c]) / static_cast<double>(bottoms.size());
    }
    add_wall_with_relief(s.particles, d.wall, negated);
    Particles& p = s.particles;
    // Which wall a wall particle belongs to, through every reordering: its id (checkpointed).
    s.scene_state["upper_wall_first_id"] = static_cast<double>(p.id[first]);
    for (std::size_t i = first; i < p.size(); ++i) {
      p.z[i] = 2.0 * d.wall.z_top - p.z[i];
      p.z_ref[i] = p.z[i];
      ceiling = std::max(ceiling, p.z[i]);
    }
    const double upper_surface = d.wall.z_top + (mean_bottom - 0.5) * spacing;
    s.scene_state["upper_surface"] = upper_surface;
    s.scene_state["aperture"] = upper_surface - surface;
  }
  if (const double jitter = prm.real("wall.jitter"); jitter > 0.0)
    jitter_wall_sites(s.particles, first_wall, jitter * spacing,
                      static_cast<std::uint64_t>(prm.integer("wall.jitter_seed")), s.neighbors.box);
  compute_wall_base_density(s.particles, s.neighbors.box, s.threads);

  // A fluid particle beyond the footprint edge has run off the wall or bounced far away.
  const double far = 4.0 * d.radius + 10.0;
  s.domain.lo[0] = periodic_length_x > 0.0 ? -1e300 : d.wall.x0 - 2.0;
  s.domain.hi[0] = periodic_length_x > 0.0 ? 1e300 : d.wall.x1 + 2.0;
  s.domain.lo[1] = d.wall.y0 - 2.0;
  s.domain.hi[1] = d.wall.y1 + 2.0;
  s.domain.lo[2] = d.wall.z_top - d.wall.layers * spacing + lowest;
  s.domain.hi[2] = upper ? ceiling + spacing : (cap ? 0.0 : cz) + lift + far;
  s.model.s_fs = 0.0;
  s.model.extrapolated_wall_velocity = prm.choice("wall.velocity_model") == "extrapolated";
  // What the schedules and diagnostics of both wall scenes read back (checkpointed with the state).
  // Not |g|: it follows from the volume and parameters the set-up never reads (drop_on_wall_gravity),
  // so a set-up stage's output serves every Bond number.
  s.scene_state["wall_surface"] = surface;  // a rough wall's mean top, half a spacing up
  s.scene_state["volume"] = d.volume;
  return d;
}

double drop_on_wall_gravity(const Params& prm, const SimulationState& s) {
  return gravity_for(prm, s.scene_state.at("volume"));
}

std::vector<std::string> drop_on_wall_after_setup_keys(const Params& prm) {
  // Under by_g the drop's radius is its own key and g comes from Bo (eq. 8) only once the drop
  // has settled; under by_radius, Bo and g set the radius, so they are set-up keys.
  std::vector<std::string> keys = {"threads", "stop.end_time", "stop.max_steps"};
  if (prm.choice("gravity_mode") == "by_g") keys.insert(keys.end(), {"bond", "gravity"});
  return keys;
}

bool drop_on_wall_setup_done(const SimulationState& s) { return drop_on_wall_settle_time(s).has_value(); }

double drop_on_wall_setup_end(const Params& prm, GravityOnset onset) {
  const double end = std::max(prm.real("relax.time"), prm.real("ramp.s_fs_time"));
  return onset == GravityOnset::during_setup ? std::max(end, prm.real("ramp.gravity_time")) : end;
}

std::optional<double> drop_on_wall_settle_time(const SimulationState& s) {
  const auto it = s.scene_state.find("settle.time");
  if (it == s.scene_state.end()) return std::nullopt;
  return it->second;
}

double drop_on_wall_gravity_up_time(const Params& prm, const SimulationState& s, GravityOnset onset) {
  const auto t = drop_on_wall_settle_time(s);
  if (!t) return std::numeric_limits<double>::infinity();
  return onset == GravityOnset::during_setup ? *t : *t + prm.real("ramp.gravity_time");
}

double drop_on_wall_earliest_gravity_up_time(const Params& prm, GravityOnset onset) {
  const double settled =
      drop_on_wall_setup_end(prm, onset) + std::min(prm.real("settle.window"), prm.real("settle.max_time"));
  return onset == GravityOnset::during_setup ? settled : settled + prm.real("ramp.gravity_time");
}

namespace {
// One column's drift (drop_on_wall_drift). The line alone is fooled at the turning point of an
// oscillation (measured: R = 2 h, s_fs = 0.03 passed 1% at t = 229, in a trough of the spreading
// drop's 90-time-unit oscillation, at 68° against 77.6° once stationary); the thirds are not.
struct HeightDrift {
  double drift = -1.0;
  std::size_t samples = 0;
};
HeightDrift height_drift(const TimeSeries& series, double t, double window, const char* column) {
  HeightDrift d;
  const int ct = series.column("time"), ch = series.column(column);
  if (ct < 0 || ch < 0) return d;
  std::vector<double> ts, hs;  // newest first
  for (auto it = series.rows.rbegin(); it != series.rows.rend(); ++it) {
    const double tt = (*it)[static_cast<std::size_t>(ct)], h = (*it)[static_cast<std::size_t>(ch)];
    if (tt < t - window) break;
    if (tt > t || !std::isfinite(h)) continue;
    ts.push_back(tt);
    hs.push_back(h);
  }
  d.samples = ts.size();
  if (ts.size() < 3) return d;
  const double n = static_cast<double>(ts.size());
  double mt = 0, mh = 0;
  for (std::size_t i = ts.size(); i-- > 0;) {  // in time order
    mt += ts[i] / n;
    mh += hs[i] / n;
  }
  double stt = 0, sth = 0, third_sum[3] = {0, 0, 0};
  int third_n[3] = {0, 0, 0};
  for (std::size_t i = ts.size(); i-- > 0;) {
    stt += (ts[i] - mt) * (ts[i] - mt);
    sth += (ts[i] - mt) * (hs[i] - mh);
    const int k = std::clamp(static_cast<int>(3.0 * (ts[i] - (t - window)) / window), 0, 2);
    third_sum[k] += hs[i];
    ++third_n[k];
  }
  if (third_n[0] > 0 && third_n[1] > 0 && third_n[2] > 0 &&
      std::all_of(hs.begin(), hs.end(), [](double h) { return h == 0.0; })) {
    d.drift = 0.0;  // a size that stayed zero (no contact with a wall) does not drift
    return d;
  }
  if (!(stt > 0.0) || !(mh > 0.0) || third_n[0] == 0 || third_n[1] == 0 || third_n[2] == 0) return d;
  double lo = 1e300, hi = -1e300;
  for (int k = 0; k < 3; ++k) {
    lo = std::min(lo, third_sum[k] / third_n[k]);
    hi = std::max(hi, third_sum[k] / third_n[k]);
  }
  d.drift = std::max(std::abs(sth / stt) * window, hi - lo) / mh;
  return d;
}

void decide_settling(const Params& prm, SimulationState& s, const std::vector<std::string>& columns,
                     GravityOnset onset) {
  if (s.scene_state.count("settle.time")) return;
  const double t = s.time, setup = drop_on_wall_setup_end(prm, onset), window = prm.real("settle.window");
  const bool sampled_now = !s.series.rows.empty() && s.series.rows.back()[1] == static_cast<double>(s.step);
  const bool timed_out = t >= setup + prm.real("settle.max_time");
  if (t < setup || !(sampled_now || timed_out)) return;
  std::size_t samples = 0;
  const double drift = drop_on_wall_drift(s.series, t, window, columns, &samples);
  const bool settled = t - window >= setup && drift >= 0.0 && drift <= prm.real("settle.tolerance");
  if (!settled && !timed_out) return;
  s.scene_state["settle.time"] = t;
  s.scene_state["settle.settled"] = settled ? 1.0 : 0.0;
  s.scene_state["settle.drift"] = drift;
  s.scene_state["settle.samples"] = static_cast<double>(samples);
}

std::string g3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}
}  // namespace

double drop_on_wall_drift(const TimeSeries& series, double t, double window, const std::vector<std::string>& columns,
                          std::size_t* samples) {
  // The largest drift of the columns (any one not measurable: not measurable).
  HeightDrift d;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const HeightDrift c = height_drift(series, t, window, columns[k].c_str());
    if (k == 0 || c.drift < 0.0 || (d.drift >= 0.0 && c.drift > d.drift)) d.drift = c.drift;
    d.samples = k == 0 ? c.samples : std::min(d.samples, c.samples);
  }
  if (samples) *samples = d.samples;
  return d.drift;
}

void drop_on_wall_schedule(const Params& prm, SimulationState& s, double gravity, const double direction[3],
                           const std::vector<std::string>& settle_columns, GravityOnset onset) {
  const double t = s.time;
  const double t_sfs = prm.real("ramp.s_fs_time");
  s.model.s_fs = prm.real("wall.s_fs") * (t_sfs > 0.0 ? std::min(1.0, t / t_sfs) : 1.0);
  decide_settling(prm, s, settle_columns, onset);
  const auto settle = drop_on_wall_settle_time(s);
  s.damping = t < prm.real("relax.time") ? prm.real("relax.damping") : (!settle ? prm.real("settle.damping") : 0.0);
  const double t_g = prm.real("ramp.gravity_time");
  // Gravity ramps from t = 0 (during_setup) or from the settle time, once there is one.
  const std::optional<double> from = onset == GravityOnset::during_setup ? std::optional(0.0) : settle;
  const double ramp = !from ? 0.0 : (t_g > 0.0 ? std::clamp((t - *from) / t_g, 0.0, 1.0) : 1.0);
  for (int k = 0; k < 3; ++k) s.model.gravity[k] = gravity * ramp * direction[k];
}

void drop_on_wall_settle_results(const Params& prm, const SimulationState& s, RunResult& out,
                                 const std::vector<std::string>& columns, GravityOnset onset) {
  std::string names;
  for (const auto& c : columns) names += (names.empty() ? "" : ", ") + c;
  out.texts["settle_columns"] = names;
  const auto settle = drop_on_wall_settle_time(s);
  const double window = prm.real("settle.window"), tol = prm.real("settle.tolerance");
  const bool after = onset == GravityOnset::after_settling;
  if (!settle) {
    out.scalars["settled"] = 0.0;
    out.texts["settle_reason"] =
        "the run ended at t = " + g3(s.time) + " while the drop was still settling (set-up ended at " +
        g3(drop_on_wall_setup_end(prm, onset)) + (after ? "): gravity never came on" : "): nothing was measured");
    return;
  }
  const double drift = s.scene_state.at("settle.drift");
  const bool settled = s.scene_state.at("settle.settled") != 0.0;
  out.scalars["settle_time"] = *settle;
  out.scalars["settled"] = settled ? 1.0 : 0.0;
  if (drift >= 0.0) out.scalars["settle_height_drift"] = drift;
  const std::string what = "largest drift of " + names + ":";
  const std::string measured = drift >= 0.0 ? what + " " + g3(drift) + " over the last " + g3(window)
                                            : what + " not measurable (fewer than 3 samples in the window)";
  out.texts["settle_reason"] =
      settled ? "settled at t = " + g3(*settle) + ": " + measured + " <= settle.tolerance " + g3(tol)
              : "not settled: settle.max_time " + g3(prm.real("settle.max_time")) +
                    " after set-up passed at t = " + g3(*settle) + " with " + measured + " (settle.tolerance " +
                    g3(tol) + (after ? "); gravity came on anyway" : "); measured anyway");
}

}  // namespace fracsph::solver

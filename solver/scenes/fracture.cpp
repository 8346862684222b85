// Scene fracture (beyond the paper, issue 16): the drop of inclined_wall between two walls facing
// each other at aperture b, the fracture inclined by α as inclined_wall's wall (gravity g sin α
// along the walls, g cos α across them towards the lower one; α = 90°: a vertical fracture). The lower wall is
// inclined_wall's (flat or self-affine); the upper wall is a copy of its relief (matched, shifted
// along the slope by fracture.shift_h) or flat. A drop wider than the gap starts as a capillary
// bridge (its sites within one spacing of the upper wall are left out); a narrower one starts on
// the lower wall and may reach the upper one. On top of inclined_wall's measurement (front
// velocity, fit, static angle on the lower wall): the wetted area on each wall, whether the drop
// bridges them, and the bridge's pressure, from the virial of eq. (7) at mid-gap, beside
// Young–Laplace from its measured shape.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "solver/diagnostics.hpp"
#include "solver/far_attraction.hpp"
#include "solver/scene.hpp"
#include "solver/scenes/drop_on_wall.hpp"
#include "solver/scenes/inclined_wall.hpp"

namespace fracsph::solver {
namespace {

// A fluid particle wets a wall when a wall particle lies within this many lattice spacings (the
// first fluid layer sits at 1.22 spacings from the wall's top sites, the second beyond 2.1).
constexpr double kContactSpacings = 1.5;
// Wetted area on each wall (h²) from which on a sample counts as bridged.
constexpr double kBridgedArea = 1.0;

class Fracture final : public InclinedWall {
 public:
  std::string name() const override { return "fracture"; }
  std::string summary() const override {
    return "drop between two walls at aperture b (a fracture), gravity in its plane: bridge, wetted areas, front "
           "velocity";
  }

  std::vector<ParamDecl> parameters() const override {
    using D = ParamDecl;
    auto d = InclinedWall::parameters();
    d.push_back(D::real("fracture.aperture_h", 6.0, 1.0, 100.0,
                        "distance between the walls' mean surfaces in h (whole lattice spacings); a drop wider than "
                        "this starts as a bridge"));
    d.push_back(D::choice("fracture.upper_wall", "matched", {"matched", "flat"},
                          "the upper wall's surface: matched (the lower wall's relief, shifted by fracture.shift_h) "
                          "or flat"));
    d.push_back(D::real("fracture.shift_h", 0.0, 0.0, 1e4,
                        "matched: shift of the upper wall's relief along the slope in h (whole columns); 0 = a "
                        "constant local aperture"));
    d.push_back(D::real("measure.virial_depth", 1.2, 0.0, 10.0,
                        "the bridge pressure's sampling sphere at mid-gap has radius min(waist radius, b/2) minus "
                        "this (at least half the attraction's range, so no wall-fluid pair reaches into it)"));
    d.push_back(D::real("measure.core_depth", 3.0, 0.0, 30.0,
                        "bridge_pressure_core's sphere at mid-gap has radius min(waist radius, b/2) minus this: the "
                        "bridge's core, beyond the surface zone (H + h with the long_range cohesion)"));
    return d;
  }

  void build(const Params& prm, SimulationState& s) const override {
    UpperWall upper;
    upper.aperture = prm.real("fracture.aperture_h");
    upper.matched = prm.choice("fracture.upper_wall") == "matched";
    upper.shift_columns = std::lround(prm.real("fracture.shift_h") / s.time_step.spacing);
    build_inclined(prm, s, &upper);
  }

  std::vector<std::string> sample_columns() const override {
    auto c = InclinedWall::sample_columns();
    c.insert(c.end(),
             {"wetted_area_lower", "wetted_area_upper", "bridge_waist_radius", "bridge_pressure", "bridged",
              "bridge_pressure_plane", "bridge_plane_force", "bridge_pressure_lateral", "bridge_pressure_core"});
    return c;
  }

  void sample(const Params& prm, const SimulationState& s, std::vector<double>& row) const override {
    InclinedWall::sample(prm, s, row);
    const Bridge b = bridge_of(prm, s);
    row.insert(row.end(), {b.wetted_lower, b.wetted_upper, b.waist_radius, b.pressure, b.bridged ? 1.0 : 0.0,
                           b.pressure_plane, b.plane_force, b.pressure_lateral, b.pressure_core});
  }

  void finish(const Params& prm, const SimulationState& s, RunResult& out) const override {
    InclinedWall::finish(prm, s, out);
    const double window = prm.real("measure.last_velocity_window"), t0 = s.time - window;
    const double lower = window_mean(s.series, "wetted_area_lower", t0, s.time);
    const double upper = window_mean(s.series, "wetted_area_upper", t0, s.time);
    const double waist = window_mean(s.series, "bridge_waist_radius", t0, s.time);
    const double gap = s.scene_state.at("aperture");
    out.scalars["fracture_aperture"] = gap;
    out.scalars["wetted_area_lower"] = lower;
    out.scalars["wetted_area_upper"] = upper;
    // Bridged: in every sample of the window (a bridge that broke, or a drop on each wall, is not).
    const bool bridged = window_mean(s.series, "bridged", t0, s.time) == 1.0 && waist > 0.0;
    out.scalars["bridged"] = bridged ? 1.0 : 0.0;
    // The front and rear angles of a side profile mean nothing for a drop that touches the upper
    // wall (its top slab is that contact): left out then.
    if (lower > 0.0 && upper > 0.0) {
      for (auto it = out.scalars.begin(); it != out.scalars.end();) {
        const std::string& k = it->first;
        const bool edge = k.find("contact_angle_advancing") != std::string::npos ||
                          k.find("contact_angle_receding") != std::string::npos ||
                          k.find("contact_angle_hysteresis") != std::string::npos ||
                          k.find("contact_angle_edge_samples") != std::string::npos;
        it = edge ? out.scalars.erase(it) : std::next(it);
      }
      out.texts["contact_angle_edges"] = "not measured: the drop touches both walls";
    }
    out.texts["wetted_area_method"] =
        "fluid particles with a particle of that wall within 1.5 lattice spacings, times spacing^2, mean over the "
        "last measure.last_velocity_window; bridged = in every sample of that window both areas >= 1 h^2 and fluid "
        "at mid-gap";
    if (!bridged) return;
    out.scalars["bridge_waist_radius"] = waist;
    const WindowStats p = window_stats(s.series, "bridge_pressure", t0);
    if (p.count > 0) {
      out.scalars["bridge_pressure"] = p.mean;
      out.scalars["bridge_pressure_stderr"] = p.stderr_;
    }
    // Young–Laplace from the shape: ΔP = σ (1/w − 1/r₁), r₁ the meridian's radius through the
    // contact circles (radius a, the mean of both walls') and the waist (w) at mid-gap.
    const double a = std::sqrt(0.5 * (lower + upper) / std::numbers::pi), sag = a - waist;
    const double sigma = prm.real("fluid.surface_tension");
    out.scalars["bridge_laplace_pressure"] = sigma * (1.0 / waist - 2.0 * sag / (0.25 * gap * gap + sag * sag));
    out.scalars["bridge_contact_radius"] = a;
    // The normal stress across the mid-plane, and Young–Laplace from the waist's own curvature
    // (measured on the final state, away from the walls' foot).
    const WindowStats pp = window_stats(s.series, "bridge_pressure_plane", t0);
    if (pp.count > 0) {
      out.scalars["bridge_pressure_plane"] = pp.mean;
      out.scalars["bridge_pressure_plane_stderr"] = pp.stderr_;
    }
    const WindowStats pf = window_stats(s.series, "bridge_plane_force", t0);
    if (pf.count > 0) {
      out.scalars["bridge_plane_force"] = pf.mean;
      out.scalars["bridge_plane_force_stderr"] = pf.stderr_;
    }
    const WindowStats pl = window_stats(s.series, "bridge_pressure_lateral", t0);
    if (pl.count > 0) {
      out.scalars["bridge_pressure_lateral"] = pl.mean;
      out.scalars["bridge_pressure_lateral_stderr"] = pl.stderr_;
    }
    // The core's pressure, and the surface tension that balances it with the force across the
    // whole mid-plane: F = P_core π w² − 2π w σ.
    const WindowStats pc = window_stats(s.series, "bridge_pressure_core", t0);
    if (pc.count > 0) {
      out.scalars["bridge_pressure_core"] = pc.mean;
      out.scalars["bridge_pressure_core_stderr"] = pc.stderr_;
      if (pf.count > 0)
        out.scalars["bridge_surface_tension_balance"] =
            0.5 * pc.mean * waist - pf.mean / (2.0 * std::numbers::pi * waist);
    }
    if (const auto k = meridian_curvature(s)) {
      out.scalars["bridge_meridian_curvature"] = *k;
      out.scalars["bridge_laplace_pressure_meridian"] = sigma * (1.0 / waist - *k);
    }
    out.texts["bridge_pressure_method"] =
        "bridge_pressure: virial pressure of eq. (7) (pair forces and the long-range attraction, fluid pairs) in a "
        "sphere at mid-gap on the drop's axis, radius min(waist, b/2) - measure.virial_depth, NaN where below h/2 or "
        "crossing the periodic end; bridge_laplace_pressure = fluid.surface_tension (1/w - 2 (a - w) / ((b/2)^2 + "
        "(a - w)^2)): waist radius w from the fluid in the two lattice layers at mid-gap (area from its count and "
        "density), contact "
        "radius a from the mean wetted area, b = fracture_aperture. bridge_pressure_plane: the normal stress across "
        "the mid-gap plane (method of planes: the z-force of the fluid pairs crossing it, pressure and pair forces "
        "and the long-range attraction, per area) in a disk on the drop's axis of radius waist - "
        "measure.virial_depth; the sphere of bridge_pressure is smaller than the attraction's range and reaches "
        "into the walls' force field and the liquid's layering. bridge_plane_force: the force across the whole "
        "mid-plane (disk of radius waist + the attraction's range + h), negative when the halves attract. "
        "bridge_pressure_lateral: the normal stress across the plane through the axis normal to y, in a disk at "
        "mid-gap of the sphere's radius, at most the distance that keeps the walls' reach (the attraction's range, h "
        "without it) from their top layers, so that no wall pair crosses it; NaN where below h/2. "
        "bridge_pressure_core: the virial pressure in a sphere at mid-gap of radius min(waist, b/2) - "
        "measure.core_depth (beyond the surface zone, whose tangential stress the larger regions hold; absent where "
        "below h/2); bridge_surface_tension_balance = P_core w / 2 - F / (2 pi w), F = bridge_plane_force (the force "
        "balance across the mid-plane). "
        "bridge_laplace_pressure_meridian = fluid.surface_tension (1/w - k), k = "
        "bridge_meridian_curvature (1/r1, positive for a concave meridian) from a least-squares parabola r = r0 + "
        "(k/2) z^2 through the fluid's edge (the mean radius of the outermost tenth of the particles, plus half a "
        "spacing) in slabs two lattice layers thick, more than h from both wall surfaces, in the final state";
  }

 protected:
  // A bridge's height is the gap: it settles by its wetted area on each wall as well.
  [[nodiscard]] const std::vector<std::string>& settle_columns() const override {
    static const std::vector<std::string> columns = {"droplet_height", "wetted_area_lower", "wetted_area_upper"};
    return columns;
  }

 private:
  struct Bridge {
    double wetted_lower = 0.0, wetted_upper = 0.0;  // h²
    double waist_radius = 0.0;
    double pressure = std::numeric_limits<double>::quiet_NaN();
    double pressure_plane = std::numeric_limits<double>::quiet_NaN();    // across the mid-plane
    double plane_force = std::numeric_limits<double>::quiet_NaN();       // across all of it
    double pressure_lateral = std::numeric_limits<double>::quiet_NaN();  // across a plane through the axis
    double pressure_core = std::numeric_limits<double>::quiet_NaN();     // virial beyond the surface zone
    bool bridged = false;
  };

  // 1/r1 of the bridge's meridian at mid-gap (bridge_pressure_method); nullopt when fewer than
  // three slabs fit between the walls' feet.
  static std::optional<double> meridian_curvature(const SimulationState& s) {
    const Particles& p = s.particles;
    const std::size_t nf = p.n_fluid();
    const double sp = s.time_step.spacing, gap = s.scene_state.at("aperture");
    // Slab centres from mid-gap out to where a slab (±sp) stays more than h from both surfaces.
    const double mid = s.scene_state.at("wall_surface") + 0.5 * gap, half = 0.5 * gap - 1.0 - sp;
    const std::vector<double> xs = unwrapped_x(p, s.neighbors.box);
    double cx = 0.0, cy = 0.0;
    for (std::size_t i = 0; i < nf; ++i) {
      cx += xs[i] / static_cast<double>(nf);
      cy += p.y[i] / static_cast<double>(nf);
    }
    // Least squares r = r0 + c z² over the slabs (z from mid-gap), c = k/2.
    double n = 0.0, su = 0.0, sr = 0.0, suu = 0.0, sur = 0.0;
    std::vector<double> radii;
    for (double z = -half; z <= half + 1e-9; z += 0.5 * sp) {
      radii.clear();
      for (std::size_t i = 0; i < nf; ++i)
        if (p.z[i] >= mid + z - sp && p.z[i] < mid + z + sp) radii.push_back(std::hypot(xs[i] - cx, p.y[i] - cy));
      if (radii.size() < 30) continue;
      std::sort(radii.begin(), radii.end());
      const std::size_t from = radii.size() - radii.size() / 10;
      double edge = 0.0;
      for (std::size_t k = from; k < radii.size(); ++k) edge += radii[k] / static_cast<double>(radii.size() - from);
      edge += 0.5 * sp;
      const double u = z * z;
      n += 1.0;
      su += u;
      sr += edge;
      suu += u * u;
      sur += u * edge;
    }
    const double det = n * suu - su * su;
    if (n < 3.0 || det <= 0.0) return std::nullopt;
    return 2.0 * (n * sur - su * sr) / det;
  }

  static Bridge bridge_of(const Params& prm, const SimulationState& s) {
    const Particles& p = s.particles;
    const NeighborList& nl = s.neighbors;
    const std::size_t nf = p.n_fluid();
    const double sp = s.time_step.spacing, lower = s.scene_state.at("wall_surface");
    const double gap = s.scene_state.at("aperture"), mid = lower + 0.5 * gap,
                 contact2 = std::pow(kContactSpacings * sp, 2);
    const auto first_upper = static_cast<std::int64_t>(s.scene_state.at("upper_wall_first_id"));
    std::size_t wet_lower = 0, wet_upper = 0, in_mid = 0;
    double mid_rho = 0.0, cy = 0.0;
    const std::vector<double> xs = unwrapped_x(p, nl.box);
    double cx = 0.0;
    for (std::size_t i = 0; i < nf; ++i) {
      cx += xs[i] / static_cast<double>(nf);
      cy += p.y[i] / static_cast<double>(nf);
      bool lo = false, up = false;
      if (nl.offsets.size() > nf)
        for (std::uint64_t k = nl.begin(i); k < nl.end(i); ++k) {
          const std::uint32_t j = nl.index[k];
          if (j < nf) continue;
          double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
          nl.box.nearest_image(dx, dy, dz);
          if (dx * dx + dy * dy + dz * dz >= contact2) continue;
          (p.id[j] < first_upper ? lo : up) = true;
        }
      wet_lower += lo;
      wet_upper += up;
      // The waist: the fluid in [mid − Δ, mid + Δ), two lattice layers whatever the gap's parity.
      if (p.z[i] >= mid - sp && p.z[i] < mid + sp) {
        ++in_mid;
        mid_rho += p.rho[i];
      }
    }
    Bridge b;
    b.wetted_lower = static_cast<double>(wet_lower) * sp * sp;
    b.wetted_upper = static_cast<double>(wet_upper) * sp * sp;
    if (in_mid > 0)
      b.waist_radius = std::sqrt(static_cast<double>(in_mid) / (mid_rho / static_cast<double>(in_mid) * 2.0 * sp) /
                                 std::numbers::pi);
    b.bridged = b.wetted_lower >= kBridgedArea && b.wetted_upper >= kBridgedArea && in_mid > 0;
    if (!b.bridged) return b;
    const double depth = prm.real("measure.virial_depth"), H = s.far_attraction.on() ? s.far_attraction.range : 1.0;
    // The axis in the periodic box (the drop may have slid many periods). Each measure is taken
    // only where it does not cross the periodic end (its pairs reach a range beyond its region).
    const double x = nl.box.wrap_any(0, cx);
    const auto inside = [&](double half_width) {
      return !nl.box.periodic[0] ||
             (x - half_width >= nl.box.lo[0] && x + half_width <= nl.box.lo[0] + nl.box.length[0]);
    };
    const std::array<double, 3> c = {x, cy, mid};
    const double rv = std::min(b.waist_radius, 0.5 * gap) - depth;
    if (rv >= 0.5 && inside(rv + 0.5 * s.far_attraction.range + nl.skin)) b.pressure = liquid_virial_pressure(s, c, rv);
    const double rc = std::min(b.waist_radius, 0.5 * gap) - prm.real("measure.core_depth");
    if (rc >= 0.5 && inside(rc + 0.5 * s.far_attraction.range + nl.skin))
      b.pressure_core = liquid_virial_pressure(s, c, rc);
    // The method of planes: the interior's normal stress across the mid-plane, and the whole
    // cross-section with its surface (the force one half of the bridge exerts on the other). Fluid
    // pairs only: wall pairs do not cross the mid-plane while the gap exceeds twice the walls' reach
    // (in narrower gaps they would, and are left out).
    const double rd = b.waist_radius - depth, all = b.waist_radius + H + 1.0;
    if (rd >= 0.5 && inside(rd + H + nl.skin)) b.pressure_plane = liquid_plane_normal_stress(s, c, rd);
    if (rd >= 0.5 && inside(all + H + nl.skin))
      b.plane_force = std::numbers::pi * all * all * liquid_plane_normal_stress(s, c, all);
    // The lateral normal stress across the plane through the axis normal to y, in a disk at mid-gap
    // that keeps the walls' reach from their top layers (so no wall pair crosses it).
    const double rl = std::min(rv, 0.5 * gap + 0.5 * sp - H);
    if (rl >= 0.5 && inside(rl + H + nl.skin)) b.pressure_lateral = liquid_plane_normal_stress(s, c, rl, 1);
    return b;
  }
};

}  // namespace

const Scene& fracture_scene() {
  static const Fracture scene;
  return scene;
}

}  // namespace fracsph::solver

#pragma once
// Measurements on the particle state: virial pressure (eq. 7), Young–Laplace surface tension
// (eq. 6), drop radius and interior density, density range, Mach number.
#include <array>
#include <vector>

#include "solver/forces.hpp"
#include "solver/neighbors.hpp"
#include "solver/particles.hpp"

namespace fracsph::solver {

std::array<double, 3> fluid_centre_of_mass(const Particles& p);

struct DropSize {
  double radius = 0.0;            // R = (3N/(4π ρ̄))^(1/3)
  double interior_density = 0.0;  // ρ̄: mean density of fluid particles deeper than 1 h
  double gyration_radius = 0.0;   // R_g (a sphere has R = √(5/3) R_g)
  std::size_t interior_count = 0;
};

// R from the drop's volume N/ρ̄, with ρ̄ the density of the interior (r < R − h), found by
// fixed-point iteration starting from the radius of gyration.
DropSize drop_size(const Particles& p, const std::array<double, 3>& centre);

// Eq. (7), corrected (physics.md): P₀ = 1/(3V) Σ_{pairs i<j, midpoint within r_virial} r_ij·f_ij
// with f_ij the pressure and pairwise pair forces (viscous forces vanish at equilibrium) and
// V = (4/3)π r_virial³. Fluid–fluid pairs only.
double virial_pressure(const Particles& p, const NeighborList& nl, const ForceModel& model,
                       const std::array<double, 3>& centre, double r_virial);

// The normal stress across the plane normal to `axis` through centre (z = centre[2] for axis 2)
// inside the disk of radius r_disk about centre (the method of planes, Todd, Evans & Daivis 1995): the z-force the
// fluid above the plane exerts on the fluid below through the fluid pairs that cross it within the disk, per disk area,
// repulsion positive (for axis 2; "above" is the side of larger coordinate); the same pressure and pair forces as
// virial_pressure. Exact for the plane (no midpoint rule), so it holds where the virial sphere would be smaller than
// the forces' range or span a layered liquid. Static part only (no kinetic term, as virial_pressure).
double plane_normal_stress(const Particles& p, const NeighborList& nl, const ForceModel& model,
                           const std::array<double, 3>& centre, double r_disk, int axis = 2);

// The diagonal of the static virial tensor, W_aa = Σ_{fluid pairs i<j} (r_ij)_a (f_ij)_a, with the pressure and pair
// forces of virial_pressure (repulsion positive), binned by the pair's midpoint along `axis`: bins[k] gains the pairs
// whose midpoint lies in [lo + k·width, lo + (k+1)·width), width > 0 (others are left out; the midpoint is not wrapped,
// so `axis` is one without periodic images, as z of liquid_slab). A bin's sum over its volume is its
// static stress (p_xx, p_yy, p_zz); the sum over a planar film gives its surface tension by the route of Kirkwood and
// Buff (liquid_slab.cpp). The far attraction adds its part with add_far_attraction_virial_profile.
using VirialDiagonal = std::array<double, 3>;
void add_virial_profile(const Particles& p, const NeighborList& nl, const ForceModel& model, int axis, double lo,
                        double width, std::vector<VirialDiagonal>& bins);

// The shape of a drop resting on a horizontal wall whose surface is the plane z = wall_surface.
// Particle centres lie half a spacing inside the liquid surface, so every outer extent gets Δ/2.
struct DropShape {
  double height = 0.0;          // H: top of the drop above the wall surface
  double base_radius = 0.0;     // a: radius of the wetted footprint (the first fluid layer)
  double contact_angle_cap = 0.0;  // degrees, spherical cap θ = 2 atan(H/a)
  double contact_angle_fit = 0.0;  // degrees, circle fitted to the hull in vertical slices; NaN if too flat to fit
  double fit_rms = 0.0;         // rms distance of the hull points from the fitted circle
  int fit_points = 0;
  double axis[2] = {0.0, 0.0};  // x, y of the drop axis (centre of mass)
  std::size_t below_wall = 0;   // fluid particles below the wall surface (should be 0)
};
// xs: the x coordinate to use for each particle (p.x, or the unwrapped x on a periodic wall).
DropShape sessile_drop_shape(const Particles& p, const std::vector<double>& xs, double wall_surface, double spacing);

// The advancing (front, toward +x) and receding (rear) contact angles of a drop moving along x
// on the plane z = wall_surface, in degrees inside the liquid. The drop's side profile: in the
// horizontal slabs of sessile_drop_shape, its foremost and rearmost x over all y (where a drop
// symmetric in y has its widest extent, in its mid-plane), counting only fluid within REACH of
// the mean x along x (a film left behind is not the drop's rear). Each side is taken as a cap
// whose centre lies under the apex: a circle centred on that vertical is fitted to the side's
// edge points as sessile_drop_shape fits its hull (the lowest slab, in the wall's range, and the
// top one left out), and each angle is where its circle meets the wall. The apex's x is where
// the two circles reach the same height (a smooth top), by bisection within a spacing of the mean
// x of the top 0.75 spacings (that mean itself when there is no such point). NaN for a side with
// fewer than 3 points. Checked on caps of known angles (tests/unit/test_drop_shape.cpp).
struct EdgeAngles {
  double front = 0.0, rear = 0.0;  // degrees
  int front_points = 0, rear_points = 0;
};
EdgeAngles sliding_drop_edge_angles(const Particles& p, const std::vector<double>& xs, double wall_surface,
                                    double spacing, double reach);

// x + image_x · L: continuous positions along a periodic x axis (p.x itself when not periodic).
std::vector<double> unwrapped_x(const Particles& p, const Periodicity& box);

// The q-quantile (0 ≤ q ≤ 1) of the fluid values v[0 .. n_fluid), by nth_element.
double fluid_quantile(const Particles& p, const std::vector<double>& v, double q);

struct DensityRange {
  double min = 0.0, max = 0.0;
};
DensityRange fluid_density_range(const Particles& p);

}  // namespace fracsph::solver

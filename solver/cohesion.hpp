#pragma once
// Cohesion: where the liquid's attraction comes from (the pairwise force of eq. 3 and its
// partner, the equation of state of eq. 5). Each model is one value of the scene key
// `fluid.cohesion`, so candidates run side by side in one campaign (docs/liquid-model.md has
// what each gave in the shear-wave test, studies/liquid-model-shear-wave.yaml).
//
//  long_range (the default from physics version 3; docs/liquid-model.md): no pair force of
//    eq. (3); cohesion is a smooth attraction φ_ij = −w_ij K ψ_H(r), poly6 of support H = 2 h
//    (fluid.far_attraction = K, fluid.far_range = H; far_attraction.hpp), walls weighted by
//    w(s_fs) (FarAttraction::weight_at: s_fs/s_ref up to s_fs 0.04), on the EOS of physics.md (cut at P = 0 below ρ₀).
//    From physics version 5 its bulk pressure is carried by a many-body repulsion on the same kernel
//    (fluid.far_repulsion), not by the SPH pressure, and walls count in the fluid's smoothed density. Measured: a
//    liquid (Poiseuille within 1.5% at g = 1e-4 and 1.6e-3; the shear wave decays without oscillating, also at μ = 0.03
//    from version 5; Couette within 5% down to a wall stress of 1e-3 on versions 5–6; from version 7, K = 0.0022 for
//    the paper's σ, its first 100 time units at 1e-3 are 6% low).
//
//  pairwise_spline (the default of physics versions 1–2): eq. (3) as in ../shared/physics.md, the
//    two-spline force s_ij (8/π)[A f(r/h₁) + B f(r/h₂)] (repulsive core, attractive well at
//    r = 0.595), with the EOS cut at P = 0 below ρ₀, so all cohesion is in the pair force.
//    Measured: a soft solid (no Poiseuille flow below a wall stress of ~0.008; the shear wave
//    oscillates instead of decaying).
//
//  vdw_pair (candidate): the van der Waals EOS of eq. (5) split into its two terms (after Nugent &
//    Posch 2000). The repulsion n kT/(1 − b n) is the SPH pressure on W (EosKind::
//    VanDerWaalsRepulsive, no cut); the attraction −a n² is a pair potential
//    φ_ij = −(s_ij/s_ref) K ψ(r) over a smooth, purely attractive, normalised kernel ψ broader than
//    W (same support, larger ⟨r²⟩), K = 2 P_s a/ρ_s², so that at s_ij = s_ref the bulk is the vdW liquid (Σ_j φ_ij/2 =
//    −a_eff ρ in the continuum). Measured: solid-like as well; the background pressure of ~16 on each term makes the
//    disordered particle packing elastic.
//
//  density_difference (candidate): a capillary energy second order in the bulk's fluctuations,
//    E = (κ/2) Σ_fluid d_i², d_i = ρ̃_i − ρ_i, the density over the broader kernel ψ (same support, larger ⟨r²⟩) (walls
//    weighted by s_fs/s_ff) minus the SPH density over W. d ≈ 0 in any uniform bulk (no pressure, and a rearrangement
//    changes E only at second order, as plain SPH's own energy at P = 0), d ≠ 0 across an interface (surface tension)
//    and next to a wall weighted below 1 (wetting). Bulk cohesion stays in the EOS. κ = fluid.cohesion_strength.
//
//  kernel_difference (candidate): φ_ij = −(s_ij/s_ref) K (ψ − W), a pair potential of zero
//    integral (no bulk pressure, only interfaces feel it), on the cut EOS. Measured: elastic too
//    (a pair potential's energy changes to first order in a rearrangement), and the cut EOS
//    leaves the drop without bulk cohesion.
#include <numbers>
#include <string>

namespace fracsph::solver {

enum class CohesionKind { LongRange, PairwiseSpline, VdwPair, KernelDifference, DensityDifference };

// The norm of the poly6 kernel of support H, 315/(64π H³) (∫ψ dV = 1).
inline double poly6_norm(double support) {
  return 315.0 / (64.0 * std::numbers::pi * support * support * support);
}

// The attraction kernel ψ of vdw_pair (normalised, ∫ψ dV = 1, support h = 1).
enum class AttractionKernel {
  WendlandC2,  // ψ = 21/(2π) (1 − r)⁴ (1 + 4r):    ⟨r²⟩ = 0.200 (W: 0.156)
  Poly6,       // ψ = 315/(64π) (1 − r²)³:          ⟨r²⟩ = 0.273
  Quartic2,    // ψ = 105/(32π) (1 − r²)²:          ⟨r²⟩ = 0.333
};

inline constexpr double vdw_pair_s_ref = 0.05;  // s_ij at which the pair sum is the full vdW −a n²

struct Cohesion {
  CohesionKind kind = CohesionKind::PairwiseSpline;
  AttractionKernel kernel = AttractionKernel::Poly6;
  // vdw_pair: F(r)/s_ij = r (c[0] + c[1] r + c[2] r² + c[3] r³ + c[4] r⁴) for r < h (< 0:
  // attractive), i.e. (K/s_ref) ψ′(r). Set by configure().
  double c[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  // kernel_difference: F(r)/s_ij = (K/s_ref) (ψ′(r) − W′(r)); c holds (K/s_ref) ψ′, w_coef = K/s_ref.
  // density_difference: c holds ψ′ itself (K = 1) and strength is κ.
  double strength = 0.01;  // K
  double w_coef = 0.0;
  double psi_norm = 0.0;  // the norm of ψ (∫ψ dV = 1)

  // Fills c from the vdW constants of eq. (5): K = 2 P_s a / ρ_s².
  void configure(double eos_a, double eos_p_s, double eos_rho_s);
};

// Eq. (3) per unit s_ij, along e_ij (> 0 repulsive), of the model K; dw = W′(r). Inline and
// branch-free for the vectorised force pass (r ≤ h = 1 there).
template <CohesionKind K>
inline double cohesion_force_shape(const Cohesion& c, double r, double dw);

// The same, dispatched at run time (diagnostics).
double cohesion_force_shape_any(const Cohesion& c, double r);

// Potential φ(r) per unit s with F = −dφ/dr, φ(h) = 0 (energy diagnostics; quadrature).
double cohesion_potential_shape(const Cohesion& c, double r);

CohesionKind parse_cohesion_kind(const std::string& name);
AttractionKernel parse_attraction_kernel(const std::string& name);

}  // namespace fracsph::solver

#include "solver/kernel.hpp"

namespace fracsph::solver {

template <>
inline double cohesion_force_shape<CohesionKind::PairwiseSpline>(const Cohesion&, double r, double) {
  return pairwise_force_shape(r);
}

template <>
inline double cohesion_force_shape<CohesionKind::VdwPair>(const Cohesion& c, double r, double) {
  return r * (c.c[0] + r * (c.c[1] + r * (c.c[2] + r * (c.c[3] + r * c.c[4]))));
}

// long_range: no pair force of eq. (3) at all (its cohesion is far_attraction.cpp's pass).
template <>
inline double cohesion_force_shape<CohesionKind::LongRange>(const Cohesion&, double, double) {
  return 0.0;
}

// density_difference has no pair force of this form (its force pass is its own); 0 here so that
// the virial and the energy's pair table leave it to their own terms.
template <>
inline double cohesion_force_shape<CohesionKind::DensityDifference>(const Cohesion&, double, double) {
  return 0.0;
}

// ψ(r) and ψ′(r)/r of the attraction kernel (for density_difference's ρ̃ and forces), r < h.
double attraction_kernel_value(const Cohesion& c, double r);

template <>
inline double cohesion_force_shape<CohesionKind::KernelDifference>(const Cohesion& c, double r, double dw) {
  return r * (c.c[0] + r * (c.c[1] + r * (c.c[2] + r * (c.c[3] + r * c.c[4])))) - c.w_coef * dw;
}

}  // namespace fracsph::solver

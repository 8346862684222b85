# Issue 16, item 3: Wenzel's law cos(theta*) = r cos(theta_flat) on gently rough walls. Drops of
# R = 5 h settle (no gravity: bond 0) on a flat wall and on three self-affine walls of one
# statistics and three seeds (Hurst 0.8, RMS 0.6 h, roll-off 8 h: roughness ratio r = 1.26 for
# seed 1 on this wall; each run records its own wall_roughness_ratio), for a hydrophilic
# (s_fs = 0.032, about 75 deg on the flat wall) and a hydrophobic (s_fs = 0.02: 111.5 deg, hull
# fit, on the flat wall at R = 2 h and bond 0 on physics version 10, the Fig. 5 set-ups) wall.
# Wenzel predicts 71 and 117 deg at r = 1.26. theta* is the mean of the settled drop's front and
# rear angles; the report's Wenzel table compares it with arccos(r cos theta_flat). With one flat
# drop per s_fs (drops have no seed of their own: flat drops differing only in a surface key are
# the same bits) its tolerance is a lower bound, the standard errors of the window means, at least
# 1 deg; flat drops of different R scatter by up to 4.5 deg at s_fs = 0.01 and 4 deg at 0.03
# (reports/fig4-contact-angles). The settle window is longer than at R = 2 h: a drop's
# oscillation period grows as R^1.5 (about 160 at R = 2 h, 630 at 5 h).
# s_fs = 0.01 was the hydrophobic wall until session 21 (about 112 deg on version 4's Fig. 4
# drops); on version 10 it is far more hydrophobic (149 deg at R = 2 h; its R = 5 h flat drop
# settled 9.16 h high on a base of radius 2.98 h), where Wenzel's r cos(theta_flat) < -1 predicts
# no wetting at all: its flat drop and seed 1 stay in the study as that case, run last.
# Each run stops at its settle decision (stop.after_settle, session 21): the angle is measured
# over the settle window before it; before session 21 the runs went on simulating the drop at rest
# to end_time 2700, 40-67% of their steps (the s_fs 0.01 drops settled at t = 1625 flat, 887 rough).
# 10 drops of ~20 000 fluid particles (~50 000 with the wall), ~0.1 s a step on one core of this
# machine at physics version 10: up to ~70 min each (a drop that has not settled by settle.max_time
# decides at t = 2650: ~40 000 steps); a Slurm job array, or several sessions: a campaign resumes
# (on another machine from an archive: fracsph archive, run --import; scripts/long-campaigns.sh).
# The rough drops do not settle from a sphere by settle.max_time (seeds 1-3 of 0.032 still
# spreading at t = 2650, session 23); settle.max_time stays 2500 (a longer one changes their ids
# and would not suffice for seed 2): README, "Roughness checks and studies".
#   fracsph run studies/wenzel.yaml -j 2 && fracsph report campaigns/wenzel
study: wenzel
scene: inclined_wall
droplet_radius_h: 5.0
bond: 0.0
fluid: {s_ff: 0.05, viscosity: 0.03}
wall: {velocity_model: extrapolated, hurst: 0.8, roughness_rms_h: 0.6, rolloff_h: 8.0}
settle: {window: 700, max_time: 2500}
stop: {end_time: 2700, after_settle: true}
# One case per drop, in the order they run: the two walls of the test, then the s_fs 0.01 pair.
cases:
  - {name: flat-0.032, wall.s_fs: 0.032}
  - {name: seed-1-0.032, wall.s_fs: 0.032, wall.surface: self_affine, wall.roughness_seed: 1}
  - {name: seed-2-0.032, wall.s_fs: 0.032, wall.surface: self_affine, wall.roughness_seed: 2}
  - {name: seed-3-0.032, wall.s_fs: 0.032, wall.surface: self_affine, wall.roughness_seed: 3}
  - {name: flat-0.02, wall.s_fs: 0.02}
  - {name: seed-1-0.02, wall.s_fs: 0.02, wall.surface: self_affine, wall.roughness_seed: 1}
  - {name: seed-2-0.02, wall.s_fs: 0.02, wall.surface: self_affine, wall.roughness_seed: 2}
  - {name: seed-3-0.02, wall.s_fs: 0.02, wall.surface: self_affine, wall.roughness_seed: 3}
  - {name: flat-0.01, wall.s_fs: 0.01}
  - {name: seed-1-0.01, wall.s_fs: 0.01, wall.surface: self_affine, wall.roughness_seed: 1}

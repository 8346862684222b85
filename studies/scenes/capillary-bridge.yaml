# A static capillary bridge in a fracture (scene fracture): a drop of R = 3 h between flat walls
# 5.3 h apart (whole lattice spacings of the 5.4 asked), s_fs = 0.03, no gravity. Its pressure
# (virial at mid-gap, bridge_pressure) against Young-Laplace from its shape
# (bridge_laplace_pressure): README "Fractures". About 4 min on one core.
scene: fracture
droplet_radius_h: 3.0
bond: 0.0
inclination_deg: 0
fluid: {s_ff: 0.05, viscosity: 0.03}
wall: {s_fs: 0.03}
fracture: {aperture_h: 5.4}
stop: {end_time: 900}
measure: {last_velocity_window: 200}
snapshots: {every: 2000}

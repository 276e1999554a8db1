# README main job. Periodic gravity-driven pipe, bubbly start -> Taylor bubbles (thesis §4.4.1, Tab. 4.5-4.7 as
# corrected in spec seed-cases §7). Channel H = 0.1 m, 0.6 m long, periodic in x, no-slip walls;
# liquid (ρ 5) and gas (ρ 1, μ_g = μ_l / 2); body force g_x = 1 m/s²;
# Re = g H³ / (8 ν_l²) = 50, Bo = Δρ g H² / σ = 0.7848, La = σ ρ_l H / μ_l² = 408.
# Start: 27.25 % gas as 12 bubbles of R = 0.2 H and 9 of R/3 (13 large-bubble equivalents),
# liquid at the Poiseuille profile u = g y (H - y) / (2 ν_l).
name: slug-periodic-re50-quick-lbm
description: README main job - the Re 50 periodic pipe at reduced resolution (40 nodes across) for 10 s
method: lbm
backend: {precision: f32, threads: 1}   # serial loops: 0.51 ms a step, two threads 0.59-0.90 (12-24)
domain: {size: [0.6, 0.1]}
fluid: {density: 5.0, viscosity: 0.0015811}        # liquid, mu_l = 0.007906 Pa s
second_fluid:
  density: 1.0
  viscosity: 0.0039528                             # gas, mu_g = mu_l / 2
  regions:
    - {shape: bubbles, count: 12, radius: 0.02, seed: 1, gap: 0.1}
    - {shape: bubbles, count: 9, radius: 0.006667, seed: 2, gap: 0.3}
surface_tension: 0.050968
body_force: [1.0, 0.0]
initial_velocity: [0.79057, 0.0]                   # U_max = g H² / (8 ν_l)
initial_profile: parabolic
boundaries:   # liquid wets the walls (thesis θ_c = 0; 10° keeps the scheme away from 0)
  left: {type: periodic}
  right: {type: periodic}
  bottom: {type: wall, contact_angle: 10.0}
  top: {type: wall, contact_angle: 10.0}
time: {t_end: 10.0}
reference: {velocity: 0.79057, length: 0.1}
lbm: {resolution: 40, u_lattice: 0.04}
output: {interval: 0.2, frame_quantity: phase, streamlines: false, fps: 15}
analysis: {slugs: {}}

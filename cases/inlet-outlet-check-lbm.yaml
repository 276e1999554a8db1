# Two-phase Zou–He inlet/outlet check (thesis §4.1, Tab. 4.2, Figs. 4.1–4.3): 10 m x 1 m channel,
# 500 x 50 nodes (Δx = 0.02 m, Δt = 1.33e-3 s), walls top and bottom, stratified start with the
# light fluid (ρ 1) above y = 0.5 m and the heavy (ρ 5) below; the left side injects each phase
# with its own constant velocity (heavy 6x faster: 1.6e-3 and 2.67e-4 lattice units), the right
# side holds p_out (= the rest pressure 0.48 l.u.: gauge 0). Dynamic viscosities 0.333 and 0.167
# l.u. as Tab. 4.2 lists (ratio 2: τ 1.194 / 0.847 with the measured viscosity law), σ = 2.2e-4
# l.u., neutral walls, no gravity. Steady after 50 000 steps = 66.5 s.
name: inlet-outlet-check-lbm
description: two-phase Zou-He velocity inlet and pressure outlet, stratified, Tab. 4.2
method: lbm
domain: {size: [10.0, 1.0]}
fluid: {density: 5.0, viscosity: 0.020050}     # heavy: ν = 0.0667 l.u.
second_fluid:
  density: 1.0
  viscosity: 0.050125                          # light: ν = 0.1667 l.u.
  regions: [{shape: layer, level: 0.5, above: true}]
surface_tension: 9.952e-4                      # 2.2e-4 l.u.
boundaries:
  left: {type: velocity, velocity: [0.024060, 0.0], second_fluid_velocity: [0.0040150, 0.0],
         second_fluid_span: [0.5, 1.0]}
  right: {type: pressure, pressure: 0.0}
  bottom: {type: wall}
  top: {type: wall}
time: {t_end: 66.5}
reference: {velocity: 0.02406, length: 1.0}
lbm: {resolution: 50, tau: 1.19444}
output: {interval: 6.65, frame_quantity: phase, streamlines: false}
analysis: {inlet_outlet: true}

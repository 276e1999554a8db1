# Capillary rise between two vertical plates (thesis §4.3.4; the thesis' density ratio 1 makes
# Jurin's law degenerate, so here the wetting fluid is twice as dense: Δρ = 1 kg/m³). Periodic
# box 10 cm x 6 cm, no-slip top and bottom; two plates 5 mm thick from y = 1 cm to 5 cm (the gas
# above the channels is connected, so is the liquid below), leaving a 2 cm gap and a 7 cm outer
# channel (across the periodic seam); 5 mm is two SPH kernel supports at 120 particles across,
# so that no wall particle sees the fluid on both sides of its plate. Plate faces lie on cell
# faces (multiples of Δx = 0.5 mm), where the half-way bounce-back puts the wall. The wetting `fluid` starts below y = 2 cm.
# In 2D the force balance on each channel's liquid is exact at any Bond number:
# Δρ g D (h̄ − z*) = 2σ cos θ, h̄ the liquid area per width, z* common to both channels, so
# h̄_gap − h̄_outer = 2σ cos θ / (Δρ g) (1/D_gap − 1/D_outer) = 7.14 mm at θ = 60° (14.3 nodes),
# `jurin_rel_error`. The capillary length sqrt(σ/(Δρ g)) = 1.41 cm is comparable to the channels,
# so the meniscus-centre heights (`meniscus_rel_error`) follow Jurin only roughly.
# Lattice values: σ = 0.01, g = 1.25e-5, τ = 1 in both fluids (equal dynamic viscosities),
# 200 x 120 nodes.
name: capillary-rise-lbm
description: capillary rise between two plates, Jurin's law, θ = 60°
method: lbm
domain: {size: [0.1, 0.06]}
fluid: {density: 2.0, viscosity: 1.0e-4}       # wetting
second_fluid:
  density: 1.0
  viscosity: 2.0e-4
  regions: [{shape: layer, level: 0.02, above: true}]
surface_tension: 1.3889e-5
body_force: [0.0, -0.069444]
solids:
  - {lower: [0.0, 0.01], upper: [0.005, 0.05], contact_angle: 60.0}
  - {lower: [0.025, 0.01], upper: [0.03, 0.05], contact_angle: 60.0}
boundaries:
  left: {type: periodic}
  right: {type: periodic}
  bottom: {type: wall}
  top: {type: wall}
time: {t_end: 60.0}
reference: {velocity: 0.005, length: 0.02}
lbm: {resolution: 120, tau: 1.0}
output: {interval: 2.0, frame_quantity: phase, streamlines: false}
analysis: {capillary_rise: {gap: [0.005, 0.025], outer: [0.03, 0.1]}}

# Capillary rise between two vertical plates (thesis §4.3.4; the thesis' density ratio 1 makes
# Jurin's law degenerate, so here the wetting fluid is twice as dense: Δρ = 1 kg/m³). Periodic
# box 10 cm x 6 cm, no-slip top and bottom; plates 2.5 mm thick from y = 1 cm to 5 cm (the gas
# above the channels is connected), one of them across the periodic seam, leaving a 2 cm gap and a
# 7.5 cm outer channel. The wetting `fluid` starts below y = 2 cm. Both channels rise by Jurin's law
# H = 2σ cos θ / (Δρ g D); the analysis compares the difference of the two meniscus heights with
# 2σ cos θ / (Δρ g) (1/D_gap − 1/D_outer) (= 7.3 mm at θ = 60°, 14.7 nodes). Lattice values: σ =
# 0.01, g = 1.25e-5, τ = 1 in both fluids (equal dynamic viscosities), 200 x 120 nodes.
# Caveat (measured): the capillary length sqrt(σ/(Δρ g)) = 1.41 cm is not much larger than the
# channels (D = 2 cm, 7.5 cm), so Jurin's small-Bond law is only approximate here; the run gives
# Δh = 8.21 mm against 7.33 mm. A fair test needs D ≪ l_c and a flat reservoir reference.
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
  - {lower: [0.0, 0.01], upper: [0.00125, 0.05], contact_angle: 60.0}
  - {lower: [0.09875, 0.01], upper: [0.1, 0.05], contact_angle: 60.0}
  - {lower: [0.02125, 0.01], upper: [0.02375, 0.05], contact_angle: 60.0}
boundaries:
  left: {type: periodic}
  right: {type: periodic}
  bottom: {type: wall}
  top: {type: wall}
time: {t_end: 60.0}
reference: {velocity: 0.005, length: 0.02}
lbm: {resolution: 120, tau: 1.0}
output: {interval: 2.0, frame_quantity: phase, streamlines: false}
analysis: {capillary_rise: {gap: [0.00125, 0.02125], outer: [0.02375, 0.09875]}}

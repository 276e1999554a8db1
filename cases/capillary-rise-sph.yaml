# Capillary rise between two vertical plates (thesis §4.3.4), SPH: the same physics as
# capillary-rise-lbm.yaml (see there: Δρ = 1 kg/m³, periodic 10 cm x 6 cm box, two 5 mm plates
# from y = 1 to 5 cm, 2 cm gap and 7 cm outer channel, wetting `fluid` below y = 2 cm, θ = 60°).
# Jurin from the exact 2D force balance on each channel's liquid: h̄_gap − h̄_outer =
# 2σ cos θ / (Δρ g)(1/D_gap − 1/D_outer) = 7.14 mm, h̄ = the liquid area per width, here the
# volumes m/ρ of the liquid particles in the channel (`jurin_rel_error`).
# 60 particles across (Δp = 1 mm), 20 across the gap, h = 2.5 Δp and p0 = the tension floor
# (background_pressure 0.01 → p0 = 2.5 σ δ_flat = 0.0098 Pa, B = 0.040 Pa). The drive that lifts
# the column, 2σ cos θ/D = 6.9e-4 Pa, is ~1 % of B, and at such small stresses the particle
# lattice holds like an elastic-plastic solid whose yield stress grows with p0 and falls with the
# kernel width (benchmarks/u_tube.py): at the thesis' h = 1.5 Δp and p0 = B the column stops at
# 24 % of Jurin, at h = 2.5 Δp it reaches 67 % (benchmarks/results/capillary-rise-sph-kernel-
# width.md); the rest is resolution: the SPH's equilibrium lies below Jurin (a column started
# above it falls below) and two resolutions fit first-order convergence to it: 4.77 mm
# (33 % short) at 60 across, 5.46 mm (23.5 %) at `--set sph.resolution=84` (28 across the gap,
# 52 min), Richardson 7.19 mm = Jurin + 0.7 % (benchmarks/results/capillary-rise-sph-
# resolution.md); 108 across: 21.9 % at 60 s, 16.2 % at 122 s and still creeping (capillary-
# rise-sph-108-122s.md, continued with `taichi-flow run --resume`); 4 % would need ≈ 490 across. A finer lattice must keep the plates' faces on
# lattice lines (90 is refused). The plates (5 Δp) are thinner than two supports; their
# particles average only the fluid of their own face (geometry/box.py side vectors). Plates are
# wall particles, a third CSF-Π phase with σ^{s,gas} = σ cos θ (sph/surface_tension.py).
name: capillary-rise-sph
description: capillary rise between two plates, Jurin's law, θ = 60°
method: sph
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
sph: {resolution: 60, h_over_dp: 2.5, background_pressure: 0.01}
output: {interval: 2.0, frame_quantity: phase, streamlines: false}
analysis: {capillary_rise: {gap: [0.005, 0.025], outer: [0.03, 0.1]}}

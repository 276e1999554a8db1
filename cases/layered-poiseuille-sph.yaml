# The same physics as layered-poiseuille-lbm.yaml (its header says what the case checks), run with
# multiphase Hu & Adams SPH: CSF-Π surface tension, harmonic-mean viscosity, equal-B
# sound speeds (corrected eq. 4.2.3); only the numerics block differs.
# Layered two-phase Poiseuille flow (spec seed-lbm §10 hook 4): heavy fluid below y = H/2, light
# fluid above, walls at y = 0 and y = H, periodic in x, driven by a uniform acceleration g along x
# (force ρ_k g in each layer). Density ratio 5, dynamic viscosity ratio 2 (the slug-flow fluids).
# Checks the viscosity law and the interface viscosity interpolation against the analytic profile.
name: layered-poiseuille-sph
description: two-layer channel flow, density ratio 5, viscosity ratio 2
method: sph
domain: {size: [0.02, 0.1]}
fluid: {density: 5.0, viscosity: 0.002}        # heavy layer: mu = 0.01 Pa s
second_fluid:
  density: 1.0
  viscosity: 0.005                             # light layer: mu = 0.005 Pa s
  regions: [{shape: layer, level: 0.05, above: true}]
surface_tension: 0.001
body_force: [0.1975, 0.0]                      # u_max = 0.1 m/s
boundaries:
  left: {type: periodic}
  right: {type: periodic}
  bottom: {type: wall}
  top: {type: wall}
time: {t_end: 6.0}
reference: {velocity: 0.1, length: 0.1}
sph: {resolution: 60, h_over_dp: 2.0, background_pressure: 1.0}
output: {interval: 1.0, frame_quantity: phase, streamlines: false}
analysis: {layered_poiseuille: true}

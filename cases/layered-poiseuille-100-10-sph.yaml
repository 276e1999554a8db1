# The same physics as layered-poiseuille-100-10-lbm.yaml (its header says what the case checks), run with
# multiphase Hu & Adams SPH: CSF-Π surface tension, harmonic-mean viscosity, equal-B
# sound speeds (corrected eq. 4.2.3); only the numerics block differs.
# Layered two-phase Poiseuille flow (spec seed-lbm §10 hook 4): heavy fluid below y = H/2, light
# fluid above, walls at y = 0 and y = H, periodic in x, driven by a uniform acceleration g along x
# (force ρ_k g in each layer). Density ratio 100, dynamic viscosity ratio 10.
# Checks the viscosity law and the interface viscosity interpolation against the analytic profile.
name: layered-poiseuille-100-10-sph
description: two-layer channel flow, density ratio 100, viscosity ratio 10
method: sph
domain: {size: [0.02, 0.1]}
fluid: {density: 100.0, viscosity: 0.001}      # heavy layer: mu = 0.1 Pa s
second_fluid:
  density: 1.0
  viscosity: 0.01                              # light layer: mu = 0.01 Pa s
  regions: [{shape: layer, level: 0.05, above: true}]
surface_tension: 0.001
body_force: [0.017394, 0.0]                     # u_max = 0.02 m/s (u_lattice 0.001: the heavy c_s is 0.069)
boundaries:
  left: {type: periodic}
  right: {type: periodic}
  bottom: {type: wall}
  top: {type: wall}
time: {t_end: 12.0}
reference: {velocity: 0.02, length: 0.1}
# Background pressure 0 (not the thesis' p0 = c²ρ0/γ): with p0 = B the Hu & Adams pressure term
# (p_a/Θ_a² + p_b/Θ_b²)∇W carries a lattice-restoring force ~p0 that is 10⁴ x the light layer's
# viscous stress μ du/dy here, and the light layer slides as a plug (measured at 30 across,
# 3.5 s: profile L2 0.21 with p0 = B, 0.021 with p0 = 0, also without shifting, and with p0 = B
# at the case's c it blows up at step 600). Shifting keeps the particles regular instead.
sph: {resolution: 60, h_over_dp: 2.0, background_pressure: 0.0, shifting: true}
output: {interval: 1.0, frame_quantity: phase, streamlines: false}
analysis: {layered_poiseuille: true}

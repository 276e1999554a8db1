# The same physics as static-bubble-1000-1000-lbm.yaml (its header says what the case checks), run with
# multiphase Hu & Adams SPH: CSF-Π surface tension, harmonic-mean viscosity, equal-B
# sound speeds (corrected eq. 4.2.3); only the numerics block differs.
# Static bubble, square to circle (thesis §4.3.3, Tab. 4.4 case (1000, 1000)): a square of side
# a = 0.33 m of second_fluid relaxes to a circle of radius R = a/√π; at rest the pressure jump is
# Laplace's σ/R. Viscosity from the Laplace number La = σ ρ_h a / μ_h² = 0.1.
name: static-bubble-1000-1000-sph
description: square bubble relaxing to a circle; Laplace pressure jump and spurious currents
method: sph
domain: {size: [1.0, 1.0]}
fluid: {density: 1000.0, viscosity: 0.064226}          # mu_h = sqrt(sigma rho_h a / La)
second_fluid:
  density: 1.0
  viscosity: 0.064226
  regions: [{shape: box, lower: [0.335, 0.335], upper: [0.665, 0.665]}]
surface_tension: 1.25
boundaries:
  left: {type: periodic}
  right: {type: periodic}
  bottom: {type: periodic}
  top: {type: periodic}
# t_end = 12 s: the viscous–capillary time μ_h R/σ is 9.6 s; at 1 s the bubble is still relaxing
# (6.5 % at 60², static-bubble-sph-1000-1000.md), at 12 s 0.22 % (static-bubble-sph-1000-12s.md).
# The light phase's c is 31.6 × the heavy one's: 31× the steps of a one-phase run.
time: {t_end: 12.0}
reference: {velocity: 0.01, length: 0.33}   # static case: only sets the Mach check
sph: {resolution: 60, h_over_dp: 2.0, background_pressure: 1.0}
output: {interval: 0.25, frame_quantity: phase, streamlines: false}
analysis: {laplace: true}

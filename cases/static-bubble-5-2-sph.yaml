# The same physics as static-bubble-5-2-lbm.yaml (its header says what the case checks), run with
# multiphase Hu & Adams SPH: CSF-Π surface tension, harmonic-mean viscosity, equal-B
# sound speeds (corrected eq. 4.2.3); only the numerics block differs.
# Static bubble, square to circle (thesis §4.3.3, Tab. 4.4 case (5, 2)): a square of side
# a = 0.33 m of second_fluid relaxes to a circle of radius R = a/√π; at rest the pressure jump is
# Laplace's σ/R. Viscosity from the Laplace number La = σ ρ_h a / μ_h² = 15.
name: static-bubble-5-2-sph
description: square bubble relaxing to a circle; Laplace pressure jump and spurious currents
method: sph
domain: {size: [1.0, 1.0]}
fluid: {density: 5.0, viscosity: 0.09095}          # mu_h = sqrt(sigma rho_h a / La)
second_fluid:
  density: 1.0
  viscosity: 0.227375
  regions: [{shape: box, lower: [0.335, 0.335], upper: [0.665, 0.665]}]
surface_tension: 1.88
boundaries:
  left: {type: periodic}
  right: {type: periodic}
  bottom: {type: periodic}
  top: {type: periodic}
time: {t_end: 3.0}
reference: {velocity: 0.01, length: 0.33}   # static case: only sets the Mach check
sph: {resolution: 60, h_over_dp: 2.0, background_pressure: 1.0}
output: {interval: 0.25, frame_quantity: phase, streamlines: false}
analysis: {laplace: true}

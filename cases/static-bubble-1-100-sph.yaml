# The same physics as static-bubble-1-100-lbm.yaml (its header says what the case checks), run with
# multiphase Hu & Adams SPH: CSF-Π surface tension, harmonic-mean viscosity, equal-B
# sound speeds (corrected eq. 4.2.3); only the numerics block differs.
# Static bubble, square to circle (thesis §4.3.3, Tab. 4.4 case (1, 100)): a square of side
# a = 0.33 m of second_fluid relaxes to a circle of radius R = a/√π; at rest the pressure jump is
# Laplace's σ/R. Viscosity from the Laplace number La = σ ρ_h a / μ_h² = 0.0015.
name: static-bubble-1-100-sph
description: square bubble relaxing to a circle; Laplace pressure jump and spurious currents
method: sph
domain: {size: [1.0, 1.0]}
fluid: {density: 1.0, viscosity: 20.342}          # mu_h = sqrt(sigma rho_h a / La)
second_fluid:
  density: 1.0
  viscosity: 0.20342
  regions: [{shape: box, lower: [0.335, 0.335], upper: [0.665, 0.665]}]
surface_tension: 1.88
boundaries:
  left: {type: periodic}
  right: {type: periodic}
  bottom: {type: periodic}
  top: {type: periodic}
# t_end 6 s, not the thesis' 3 s: the n = 4 mode of the 60² square decays at ≈ 0.65 1/s and is
# still relaxing at 3 s (Laplace error 1.84 % there, 0.54–0.75 % from 5 s on; benchmarks/results/
# static-bubble-sph-1-100-rkl2-vs-explicit.md); this case: 0.84 / 0.08 % at 60² / 100²
# (static-bubble-sph-1-100-rkl2-6s.md). The LBM case runs 4 s (its μ_h R/σ = 2 s settles).
time: {t_end: 6.0}
reference: {velocity: 0.01, length: 0.33}   # static case: only sets the Mach check
# ν_heavy = 20.3 m²/s puts the explicit viscous limit 0.125 h²/ν 51 × (60²) to 84 × (100²)
# below the acoustic one (440 000 steps for 3 s at 60²): the viscous term takes RKL2 super time
# steps instead (sph/viscous_stepping.py; 14 / 18 stages), ≈ 17 000 steps at 60².
sph: {resolution: 60, h_over_dp: 2.0, background_pressure: 1.0, viscous_time_stepping: rkl2}
output: {interval: 0.25, frame_quantity: phase, streamlines: false}
analysis: {laplace: true}

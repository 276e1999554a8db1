# Static bubble, square to circle (thesis §4.3.3, Tab. 4.4 case (1000, 1000)): a square of side
# a = 0.33 m of second_fluid relaxes to a circle of radius R = a/√π; at rest the pressure jump is
# Laplace's σ/R. Viscosity from the Laplace number La = σ ρ_h a / μ_h² = 0.1; equal kinematic
# viscosities, so μ_h/μ_l = 1000.
# Model choice (benchmarks/results/static-bubble-lbm-1000.md): the Reis & Phillips equilibrium
# (galilean_correction: false), whose shear viscosity is ν = (τ − ½)/3 in both phases, so equal ν
# means one τ = 1 everywhere. With the Hermite-corrected equilibrium ν_k = c_sk²(τ_k − ½) and
# c_s,heavy² = c_s,light²/1000, the same viscosities need τ_h = 10.5 against τ_l = 0.51: 360 % off
# at 60². The static bubble has no mean flow, so the Galilean-invariance error that the correction
# removes does not arise. t_end = 12 s: the viscous–capillary time μ_h R/σ is 9.6 s; at 3 s the
# bubble is still relaxing (error 2.3/2.5/3.4 % at 60/100/200², settled 0.97/0.80/0.49 %).
name: static-bubble-1000-1000-lbm
description: square bubble relaxing to a circle; Laplace pressure jump and spurious currents
method: lbm
backend: {precision: f64}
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
time: {t_end: 12.0}
reference: {velocity: 0.01, length: 0.33}   # static case: only sets the Mach check
lbm:
  resolution: 60
  tau: 1.0   # of fluid; the same in second_fluid (equal ν, Reis equilibrium)
  colour_gradient: {beta: 0.99, beta_reference_resolution: 60, galilean_correction: false}
output: {interval: 0.25, frame_quantity: phase, streamlines: false}
analysis: {laplace: true}

# Static bubble, square to circle (thesis §4.3.3, Tab. 4.4 case (1, 100)): a square of side
# a = 0.33 m of second_fluid relaxes to a circle of radius R = a/√π; at rest the pressure jump is
# Laplace's σ/R. Viscosity from the Laplace number La = σ ρ_h a / μ_h² = 0.0015.
name: static-bubble-1-100-lbm
description: square bubble relaxing to a circle; Laplace pressure jump and spurious currents
method: lbm
backend: {precision: f64}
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
# τ_h = 20.5 (τ_l = 0.7) instead of the thesis' 1.5 (0.51): the same viscosities (the heavy
# phase's ν = 20.3 m²/s fixes Δt ∝ (τ_h − ½)), 13.7× fewer steps; at 60² the error moves from
# 2.19 % (τ_h 5.5) to 2.31 %. t_end = 4 s: μ_h R/σ = 2.0 s; 4 s and 8 s agree to 4 digits at 60².
time: {t_end: 4.0}
reference: {velocity: 0.01, length: 0.33}   # static case: only sets the Mach check
lbm:
  resolution: 60
  tau: 20.5   # of fluid; mu_h/mu_l = (tau_h - 1/2)/(tau_l - 1/2)
  colour_gradient: {beta: 0.99, beta_reference_resolution: 60}
output: {interval: 0.25, frame_quantity: phase, streamlines: false}
analysis: {laplace: true}

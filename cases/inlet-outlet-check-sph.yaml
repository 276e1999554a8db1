# Two-phase SPH inlet/outlet buffer check (thesis §4.2, Figs. 4.5–4.7; spec seed-cases §2.2):
# 10 m x 1 m channel between no-slip walls, stratified inflow 50 % heavy (bottom, u_l = 0.12 m/s)
# / 50 % light (top, u_g = 1.4 m/s), i.e. the superficial velocities (0.06, 0.7) of Ch. 5 case 4,
# outlet at the background pressure (gauge 0). Ch. 5 fluids (Tab. 5.1): ρ 5 / 1 kg/m³,
# μ 0.01 / 0.005 Pa s, σ = 0.001 N/m. No gravity: §4.2 names none, and the LBM check
# (inlet-outlet-check-lbm.yaml) has none; with g = 1 m/s² a uniform outlet pressure is not the
# hydrostatic one, and measured here the heavy layer then drains through the outlet (its mass
# 24.2 -> 13.7 kg/m over 12 s, layer 0.5 -> 0.2 m), which tests the outlet's hydraulics rather
# than the buffers. L/Δr = 312: 31 particles across D, ≈ 10 000 particles.
# Starts at rest, stratified; 30 s. Checked: particle count stationary, mean u_x per phase within
# κh of the inlet within ±5 % of its prescribed value, mean p within κh of the outlet within ±1 %.
name: inlet-outlet-check-sph
description: two-phase SPH inlet/outlet buffers, stratified 50/50, thesis §4.2
method: sph
domain: {size: [10.0, 1.0]}
fluid: {density: 5.0, viscosity: 0.002}        # heavy: μ = 0.01 Pa s
second_fluid:
  density: 1.0
  viscosity: 0.005                             # light: μ = 0.005 Pa s
  regions: [{shape: layer, level: 0.5, above: true}]
surface_tension: 0.001
boundaries:
  left: {type: velocity, velocity: [0.12, 0.0], second_fluid_velocity: [1.4, 0.0],
         second_fluid_span: [0.5, 1.0]}
  right: {type: pressure, pressure: 0.0}
  bottom: {type: wall}
  top: {type: wall}
time: {t_end: 30.0}
reference: {velocity: 1.4, length: 1.0}
# Interface correction ε = L_ref/h (thesis §2.7.3 "for all simulations"): without it the heavy
# layer frays into single particles scattered through the light one (measured, 30 s:
# renders/inlet-outlet-check-sph-no-ic-t30s.png); with it the interface stays one line.
sph: {resolution: 31, h_over_dp: 2.0, shifting: true, interface_correction: auto}
output: {interval: 0.5, frame_quantity: phase, streamlines: false}
analysis: {inlet_outlet: true}

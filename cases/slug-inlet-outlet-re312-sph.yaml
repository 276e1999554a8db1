# The SPH twin of slug-inlet-outlet-re312-lbm.yaml: the same pipe, fluids, inlet, outlet and walls
# with multiphase SPH and inlet/outlet buffers (sph/buffers.py); only the numerics block differs.
# Inlet/outlet horizontal pipe, stratified inflow -> slugs (thesis §4.4.2). D = 1 m, L = 10 m.
# Tab. 4.8/4.9 were lost; inferred as in spec seed-cases §8:
# Ch. 5 fluids (liquid ρ 5, gas ρ 1, μ_g = μ_l / 2), g = 1 m/s², Bo = Δρ g D²/σ = 2222 -> σ =
# 1.8e-3 N/m, u_l = 2.65 m/s with Re = D u_l / ν_l = 312.5 -> ν_l = 0.00848 m²/s.
# Inlet (left): 80 % liquid below, 20 % gas on top, each phase injected at its superficial
# velocity u^s = α u with the one u = 2.65 m/s of Re (the thesis' sentence read literally):
# liquid 0.8 x 2.65 = 2.12 m/s, gas 0.2 x 2.65 = 0.53 m/s (u_g^s = 0.106, u_l^s = 1.70 m/s:
# intermittent on the Taitel-Dukler map, spec seed-ch5 §1.3). The inlet interface moves by a
# band-limited random signal (RMS 0.05 D, 0.25-4 Hz, geometry/disturbance.py), as in the LBM
# twin (measured there: without it the waves stay small over the 10 m). Outlet (right): p = p0,
# closed to backflow (the LBM twin went unstable at 7.5 s without it). Top wall free-slip,
# bottom no-slip. Start: stratified 20/80 at the liquid inlet velocity. 30 s of flow.
name: slug-inlet-outlet-re312-sph
description: inlet/outlet pipe, stratified inflow forming slugs, Re 312.5
method: sph
domain: {size: [10.0, 1.0]}
fluid: {density: 5.0, viscosity: 0.00848}
second_fluid:
  density: 1.0
  viscosity: 0.0212
  regions: [{shape: layer, level: 0.8, above: true}]
surface_tension: 1.8e-3
body_force: [0.0, -1.0]
initial_velocity: [2.12, 0.0]
boundaries:
  left: {type: velocity, velocity: [2.12, 0.0], second_fluid_velocity: [0.53, 0.0],
         second_fluid_span: [0.8, 1.0], interface_disturbance: {amplitude: 0.05}}
  right: {type: pressure, pressure: 0.0, backflow: block}
  bottom: {type: wall}
  top: {type: wall, slip: true}
time: {t_end: 30.0}
reference: {velocity: 2.65, length: 1.0}
# L/Δr = 312: the thesis' 10 000-particle SPH pipe (Figs. 4.5, 5.x lowest resolution)
sph: {resolution: 31, h_over_dp: 2.0, shifting: true}
output: {interval: 0.25, frame_quantity: phase, streamlines: false}
# Slug: a cross-section ≥ 98 % liquid (a full column of particles at 31 across; the 0.9 default
# would count the thin gas film of this 92 % liquid pipe as slugs). Statistics from 5 s on
# (the thesis: velocities settle after ≈ 4 s; the first slugs reach the outlet at ≈ 4.5 s).
analysis: {slugs: {probe: 1.0, dp_length: 0.1, slug_threshold: 0.98, statistics_from: 5.0}}

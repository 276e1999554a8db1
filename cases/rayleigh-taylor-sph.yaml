# The same physics as rayleigh-taylor-lbm.yaml (its header says what the case checks), run with
# multiphase Hu & Adams SPH: CSF-Π surface tension, harmonic-mean viscosity, equal-B
# sound speeds (corrected eq. 4.2.3); only the numerics block differs.
# Rayleigh–Taylor instability (thesis §4.3.2 after Grenier et al. 2009): heavy fluid (ρ 1.8) above
# light (ρ 1) in a closed 1 m x 2 m box, interface y = 1 − 0.15 sin(2πx), no surface tension,
# equal kinematic viscosities, Re = sqrt((H/2)³ g)/ν = 420, g = 9.81 m/s². 141 x 282 nodes (the
# thesis' 40 000); τ_heavy = 0.6495 puts g at the thesis' 1e-4 lattice units. t_g = sqrt(H/g) =
# 0.4515 s; frames at t/t_g = 1, 3, 5 and the bubble/spike tip heights every output.
name: rayleigh-taylor-sph
description: Rayleigh-Taylor instability, density ratio 1.8, Re 420
method: sph
domain: {size: [1.0, 2.0]}
fluid: {density: 1.8, viscosity: 7.4574e-3}
second_fluid:
  density: 1.0
  viscosity: 7.4574e-3
  regions: [{shape: layer, level: 1.0, amplitude: -0.15, wavelength: 1.0, waveform: sin}]
body_force: [0.0, -9.81]
boundaries:
  left: {type: wall}
  right: {type: wall}
  bottom: {type: wall}
  top: {type: wall}
time: {t_end: 2.2575}                  # 5 t_g
reference: {velocity: 3.132, length: 1.0}   # sqrt(g L)
# Numerics measured at 100 particles across y, spike tip at t = 1 s (LBM at 142: ~0.30 m):
#   h/Δp 1.5, p0 = B (thesis): 0.790 (stalls) · h/Δp 2, p0 = B: 0.551 · h/Δp 1.5, p0 = 0.2 B:
#   0.456 · h/Δp 2, p0 = 0.2 B: 0.399 · h/Δp 2, p0 = 0.05 B: 0.345. A large background pressure
#   locks the particles at the interface and damps the instability; hence these values.
sph: {resolution: 142, h_over_dp: 2.0, background_pressure: 0.05}   # 10 082 particles; thesis 40 000
output: {interval: 0.090302, frame_quantity: phase, streamlines: false}   # t_g / 5
analysis: {rayleigh_taylor: true}

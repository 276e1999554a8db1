# The same physics as contact-angle-lbm.yaml (its header says what the case checks), run with
# multiphase SPH: the wall is a third phase of CSF-Π with σ^{s,second} − σ^{s,fluid} = σ cos θ,
# the non-negative pair (Young, θ through fluid); only the numerics block differs.
# Droplet on a wall (thesis §4.3.3, Fig. 4.31): a 0.33 m x 0.165 m rectangle of `fluid` on the
# bottom wall relaxes to a circular cap whose angle is set by the wetting condition (gradient
# re-orientation, Xu 2017). Density and viscosity ratio 1, 100 x 100 nodes; σ and ν as the (1, 1)
# static bubble (La = 15). The angle is measured through the droplet (`fluid`); the second fluid
# fills the rest of the box (three boxes around the droplet). Top wall neutral (90°).
# 8 s: obtuse droplets dewet slowly (150° measured 139.3° at 4 s, 143.0° at 8 s at 100²);
# summary.json's contact_angle_drift_deg is the change over the last quarter of the run.
name: contact-angle-sph
description: droplet on a wall relaxing to the prescribed contact angle
method: sph
domain: {size: [1.0, 1.0]}
fluid: {density: 1.0, viscosity: 0.20342}
second_fluid:
  density: 1.0
  viscosity: 0.20342
  regions:
    - {shape: box, lower: [0.0, 0.0], upper: [0.335, 1.0]}
    - {shape: box, lower: [0.665, 0.0], upper: [1.0, 1.0]}
    - {shape: box, lower: [0.0, 0.165], upper: [1.0, 1.0]}
surface_tension: 1.88
boundaries:
  left: {type: periodic}
  right: {type: periodic}
  bottom: {type: wall, contact_angle: 60.0}
  top: {type: wall}
time: {t_end: 8.0}
reference: {velocity: 0.01, length: 0.33}
sph: {resolution: 100, h_over_dp: 2.0, background_pressure: 1.0}
output: {interval: 0.5, frame_quantity: phase, streamlines: false}
analysis: {contact_angle: {wall: bottom}}

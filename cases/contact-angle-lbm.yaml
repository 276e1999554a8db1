# Droplet on a wall (thesis §4.3.3, Fig. 4.31): a 0.33 m x 0.165 m rectangle of `fluid` on the
# bottom wall relaxes to a circular cap whose angle is set by the wetting condition (default
# `lbm.colour_gradient.wetting: geometric`, the Ding & Spelt value on artanh ψ). Density and
# viscosity ratio 1, 100 x 100 nodes; σ and ν as the (1, 1) static bubble (La = 15). The angle is
# measured through the droplet (`fluid`); the second fluid fills the rest of the box (three boxes
# around the droplet). Top wall neutral (90°).
name: contact-angle-lbm
description: droplet on a wall relaxing to the prescribed contact angle
method: lbm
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
time: {t_end: 8.0}   # the 30° droplet still spreads at 4 s (-0.5° over the last second)
reference: {velocity: 0.01, length: 0.33}
lbm:
  resolution: 100
  tau: 1.0
  colour_gradient: {beta: 0.99}   # not scaled with resolution: 1.26° mean error at 100²
                                  # against 1.75° with the static bubble's (60/N)^(5/8), both
                                  # with the wall condition on ψ itself (contact-angle-lbm-
                                  # scaled-beta.md); 0.94° on artanh ψ (contact-angle-lbm.md)
output: {interval: 0.5, frame_quantity: phase, streamlines: false}
analysis: {contact_angle: {wall: bottom}}

name: slug-periodic-re500-lbm
description: periodic pipe, bubbly flow coalescing into annular flow expected, Re
  500
method: lbm
backend:
  arch: auto
  precision: f32
  threads: 1
domain:
  size:
  - 0.6
  - 0.1
fluid:
  density: 5.0
  viscosity: 0.0005
second_fluid:
  density: 1.0
  viscosity: 0.0125
  regions:
  - shape: bubbles
    count: 12
    seed: 1
    gap: 0.1
    repeat: 1
    centre: null
    radius: 0.02
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: bubbles
    count: 9
    seed: 2
    gap: 0.3
    repeat: 1
    centre: null
    radius: 0.006667
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
surface_tension: 0.050968
solids: []
body_force:
- 1.0
- 0.0
boundaries:
  left:
    type: periodic
    velocity: null
    pressure: null
    slip: false
    second_fluid_velocity: null
    second_fluid_span: null
    interface_disturbance: null
    ramp_time: 0.0
    backflow: allow
    contact_angle: null
  right:
    type: periodic
    velocity: null
    pressure: null
    slip: false
    second_fluid_velocity: null
    second_fluid_span: null
    interface_disturbance: null
    ramp_time: 0.0
    backflow: allow
    contact_angle: null
  bottom:
    type: wall
    velocity: null
    pressure: null
    slip: false
    second_fluid_velocity: null
    second_fluid_span: null
    interface_disturbance: null
    ramp_time: 0.0
    backflow: allow
    contact_angle: 10.0
  top:
    type: wall
    velocity: null
    pressure: null
    slip: false
    second_fluid_velocity: null
    second_fluid_span: null
    interface_disturbance: null
    ramp_time: 0.0
    backflow: allow
    contact_angle: 10.0
initial_velocity:
- 2.5
- 0.0
initial_profile: parabolic
fluid_region: null
time:
  t_end: 5.0
steady: null
reference:
  velocity: 2.5
  length: 0.1
lbm:
  resolution: 40
  u_lattice: 0.04
  tau: null
  collision: mrt
  rates: null
  bounce_back: halfway
  allow_high_mach: false
  max_mach: 0.5
  check_interval: 500
  colour_gradient:
    beta: 0.99
    beta_reference_resolution: null
    alpha_light: 0.2
    delta: 0.1
    rate_ratio: 0.8
    galilean_correction: true
    q_rate: magic
    wetting: geometric
    energy_source: false
    viscosity_law: measured
sph: null
output:
  interval: 0.2
  vtk: false
  frames: true
  movie: true
  frame_quantity: phase
  streamlines: false
  fps: 12
  renderer: matplotlib
  checkpoint_interval: null
analysis:
  ghia: null
  average_last: 0.0
  poiseuille: false
  hydrostatic: false
  dam_break: null
  laplace: false
  slugs:
    slug_threshold: 0.9
    probe: 0.5
    dp_length: 1.0
    sample_interval: null
    statistics_from: 0.0
  contact_angle: null
  inlet_outlet: false
  capillary_rise: null
  rayleigh_taylor: false
  layered_poiseuille: false

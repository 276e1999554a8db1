name: slug-inlet-outlet-re312-lbm
description: inlet/outlet pipe, stratified inflow forming slugs, Re 312.5
method: lbm
backend:
  arch: auto
  precision: f64
  threads: 1
domain:
  size:
  - 10.0
  - 1.0
fluid:
  density: 5.0
  viscosity: 0.00848
second_fluid:
  density: 1.0
  viscosity: 0.0212
  regions:
  - shape: layer
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre: null
    radius: null
    lower: null
    upper: null
    level: 0.8
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: true
surface_tension: 0.0018
solids: []
body_force:
- 0.0
- -1.0
boundaries:
  left:
    type: velocity
    velocity:
    - 2.12
    - 0.0
    pressure: null
    slip: false
    second_fluid_velocity:
    - 0.53
    - 0.0
    second_fluid_span:
    - 0.8
    - 1.0
    interface_disturbance:
      amplitude: 0.05
      band:
      - 0.25
      - 4.0
      modes: 64
      seed: 0
    ramp_time: 0.0
    backflow: allow
    contact_angle: null
  right:
    type: pressure
    velocity: null
    pressure: 0.0
    slip: false
    second_fluid_velocity: null
    second_fluid_span: null
    interface_disturbance: null
    ramp_time: 0.0
    backflow: block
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
    contact_angle: null
  top:
    type: wall
    velocity: null
    pressure: null
    slip: true
    second_fluid_velocity: null
    second_fluid_span: null
    interface_disturbance: null
    ramp_time: 0.0
    backflow: allow
    contact_angle: null
initial_velocity:
- 2.12
- 0.0
initial_profile: uniform
fluid_region: null
time:
  t_end: 120.0
steady: null
reference:
  velocity: 2.65
  length: 1.0
lbm:
  resolution: 50
  u_lattice: 0.05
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
  interval: 0.25
  vtk: false
  frames: false
  movie: false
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
    slug_threshold: 0.98
    probe: 1.0
    dp_length: 0.1
    sample_interval: null
    statistics_from: 5.0
  contact_angle: null
  inlet_outlet: false
  capillary_rise: null
  rayleigh_taylor: false
  layered_poiseuille: false

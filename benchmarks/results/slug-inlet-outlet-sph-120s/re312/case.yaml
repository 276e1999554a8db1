name: slug-inlet-outlet-re312-sph
description: inlet/outlet pipe, stratified inflow forming slugs, Re 312.5
method: sph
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
lbm: null
sph:
  resolution: 31
  h_over_dp: 2.0
  kernel: wendland_c2
  density: summation
  gamma: 7.0
  density_variation: 0.01
  sound_speed: null
  shifting: true
  shifting_coefficient: 2.0
  shifting_alpha_n: 0.1
  transport_velocity: false
  interface_correction: null
  capillary_sound_speed: with_density_variation
  background_pressure: 1.0
  tension_pressure_floor: 2.5
  clamp_negative_pressure: false
  eta: 0.01
  viscous_time_stepping: explicit
  kernel_correction: false
  artificial_viscosity: 0.0
  density_diffusion: 0.0
  wall_pressure: shepard
  wall_layers: null
  settling_time: 0.0
  buffer_capacity: 0.5
  inlet_row_shear: false
  cells_per_support: 2
  neighbour_capacity: 2.0
  reorder_interval: 25
  check_interval: 200
  max_mach: 0.5
  max_density_variation: 0.2
output:
  interval: 0.25
  vtk: false
  frames: false
  movie: false
  frame_quantity: phase
  streamlines: false
  fps: 12
  renderer: matplotlib
  checkpoint_interval: 10.0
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

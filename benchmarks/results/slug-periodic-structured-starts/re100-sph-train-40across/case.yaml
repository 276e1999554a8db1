name: slug-periodic-re100-sph-train-start
description: periodic pipe, bubbly flow coalescing into Taylor bubbles, Re 100
method: sph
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
  viscosity: 0.001118
second_fluid:
  density: 1.0
  viscosity: 0.0027951
  regions:
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.025
    - 0.05
    radius: 0.02
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.075
    - 0.05
    radius: 0.02
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.125
    - 0.05
    radius: 0.02
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.175
    - 0.05
    radius: 0.02
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.1
    - 0.015
    radius: 0.008164966
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.1
    - 0.085
    radius: 0.008164966
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.225
    - 0.05
    radius: 0.02
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.275
    - 0.05
    radius: 0.02
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.325
    - 0.05
    radius: 0.02
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.375
    - 0.05
    radius: 0.02
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.3
    - 0.015
    radius: 0.008164966
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.3
    - 0.085
    radius: 0.008164966
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.425
    - 0.05
    radius: 0.02
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.475
    - 0.05
    radius: 0.02
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.525
    - 0.05
    radius: 0.02
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.575
    - 0.05
    radius: 0.02
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.5
    - 0.015
    radius: 0.008164966
    lower: null
    upper: null
    level: null
    amplitude: 0.0
    wavelength: null
    waveform: cos
    above: false
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.5
    - 0.085
    radius: 0.008164966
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
- 1.118
- 0.0
initial_profile: parabolic
fluid_region: null
time:
  t_end: 10.0
steady: null
reference:
  velocity: 1.118
  length: 0.1
lbm: null
sph:
  resolution: 40
  h_over_dp: 2.0
  kernel: wendland_c2
  density: summation
  gamma: 7.0
  density_variation: 0.01
  sound_speed: null
  shifting: false
  shifting_coefficient: 2.0
  shifting_alpha_n: 0.1
  transport_velocity: false
  interface_correction: null
  capillary_sound_speed: with_density_variation
  background_pressure: 0.25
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
  vtk: true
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

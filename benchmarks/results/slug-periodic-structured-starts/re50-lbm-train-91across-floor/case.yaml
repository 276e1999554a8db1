name: slug-periodic-re50-lbm-train-start
description: periodic pipe, bubbly flow coalescing into Taylor bubbles, Re 50
method: lbm
backend:
  arch: auto
  precision: f64
  threads: 1
domain:
  size:
  - 0.6
  - 0.1
fluid:
  density: 5.0
  viscosity: 0.0015811
second_fluid:
  density: 1.0
  viscosity: 0.0039528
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
- 0.79057
- 0.0
initial_profile: parabolic
fluid_region: null
time:
  t_end: 10.0
steady: null
reference:
  velocity: 0.79057
  length: 0.1
lbm:
  resolution: 91
  u_lattice: 0.03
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
    direction_floor: 0.03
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
  interval: 0.5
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

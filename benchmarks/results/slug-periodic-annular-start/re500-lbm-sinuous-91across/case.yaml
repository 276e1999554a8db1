name: slug-periodic-re500-lbm-sinuous-core
description: periodic pipe, bubbly flow coalescing into annular flow expected, Re
  500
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
  viscosity: 0.0005
second_fluid:
  density: 1.0
  viscosity: 0.00125
  regions:
  - shape: circle
    count: null
    seed: 0
    gap: 0.2
    repeat: 1
    centre:
    - 0.0
    - 0.05
    radius: 0.0135081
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
    - 0.01
    - 0.05370820393249937
    radius: 0.0135081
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
    - 0.02
    - 0.05705342302750968
    radius: 0.0135081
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
    - 0.029999999999999995
    - 0.05970820393249937
    radius: 0.0135081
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
    - 0.04
    - 0.061412678195541845
    radius: 0.0135081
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
    - 0.05
    - 0.062
    radius: 0.0135081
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
    - 0.05999999999999999
    - 0.061412678195541845
    radius: 0.0135081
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
    - 0.07
    - 0.05970820393249937
    radius: 0.0135081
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
    - 0.08
    - 0.057053423027509674
    radius: 0.0135081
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
    - 0.09
    - 0.053708203932499365
    radius: 0.0135081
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
    - 0.049999999999999996
    radius: 0.0135081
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
    - 0.11
    - 0.04629179606750063
    radius: 0.0135081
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
    - 0.11999999999999998
    - 0.04294657697249033
    radius: 0.0135081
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
    - 0.13
    - 0.04029179606750063
    radius: 0.0135081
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
    - 0.14
    - 0.03858732180445816
    radius: 0.0135081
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
    - 0.15
    - 0.038000000000000006
    radius: 0.0135081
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
    - 0.16
    - 0.03858732180445816
    radius: 0.0135081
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
    - 0.16999999999999998
    - 0.040291796067500635
    radius: 0.0135081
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
    - 0.18
    - 0.04294657697249033
    radius: 0.0135081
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
    - 0.19
    - 0.04629179606750063
    radius: 0.0135081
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
    - 0.2
    - 0.05000000000000001
    radius: 0.0135081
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
    - 0.21
    - 0.053708203932499365
    radius: 0.0135081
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
    - 0.22
    - 0.05705342302750968
    radius: 0.0135081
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
    - 0.22999999999999998
    - 0.05970820393249937
    radius: 0.0135081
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
    - 0.23999999999999996
    - 0.061412678195541845
    radius: 0.0135081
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
    - 0.25
    - 0.062
    radius: 0.0135081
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
    - 0.26
    - 0.06141267819554184
    radius: 0.0135081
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
    - 0.26999999999999996
    - 0.05970820393249937
    radius: 0.0135081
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
    - 0.28
    - 0.05705342302750967
    radius: 0.0135081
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
    - 0.29
    - 0.05370820393249938
    radius: 0.0135081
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
    - 0.05000000000000001
    radius: 0.0135081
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
    - 0.30999999999999994
    - 0.04629179606750066
    radius: 0.0135081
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
    - 0.32
    - 0.04294657697249031
    radius: 0.0135081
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
    - 0.33
    - 0.04029179606750062
    radius: 0.0135081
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
    - 0.33999999999999997
    - 0.03858732180445816
    radius: 0.0135081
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
    - 0.35
    - 0.038000000000000006
    radius: 0.0135081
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
    - 0.36
    - 0.03858732180445816
    radius: 0.0135081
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
    - 0.37
    - 0.04029179606750064
    radius: 0.0135081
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
    - 0.38
    - 0.042946576972490325
    radius: 0.0135081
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
    - 0.38999999999999996
    - 0.046291796067500626
    radius: 0.0135081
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
    - 0.4
    - 0.05000000000000002
    radius: 0.0135081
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
    - 0.41
    - 0.053708203932499365
    radius: 0.0135081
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
    - 0.42
    - 0.057053423027509674
    radius: 0.0135081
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
    - 0.43
    - 0.05970820393249937
    radius: 0.0135081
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
    - 0.44
    - 0.061412678195541845
    radius: 0.0135081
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
    - 0.45
    - 0.062
    radius: 0.0135081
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
    - 0.45999999999999996
    - 0.061412678195541845
    radius: 0.0135081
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
    - 0.47
    - 0.05970820393249938
    radius: 0.0135081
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
    - 0.4799999999999999
    - 0.0570534230275097
    radius: 0.0135081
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
    - 0.49
    - 0.05370820393249938
    radius: 0.0135081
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
    - 0.04999999999999999
    radius: 0.0135081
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
    - 0.51
    - 0.04629179606750062
    radius: 0.0135081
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
    - 0.52
    - 0.0429465769724903
    radius: 0.0135081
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
    - 0.5299999999999999
    - 0.04029179606750065
    radius: 0.0135081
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
    - 0.5399999999999999
    - 0.03858732180445816
    radius: 0.0135081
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
    - 0.55
    - 0.038000000000000006
    radius: 0.0135081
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
    - 0.56
    - 0.038587321804458175
    radius: 0.0135081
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
    - 0.57
    - 0.04029179606750064
    radius: 0.0135081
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
    - 0.58
    - 0.04294657697249032
    radius: 0.0135081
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
    - 0.59
    - 0.04629179606750065
    radius: 0.0135081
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
  t_end: 10.0
steady: null
reference:
  velocity: 2.5
  length: 0.1
lbm:
  resolution: 91
  u_lattice: 0.06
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

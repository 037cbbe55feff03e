# Niederer et al. 2011 (Phil. Trans. R. Soc. A 369:4331), N-version cardiac electrophysiology
# benchmark: a 20 x 7 x 3 mm slab, fibers along x, ten Tusscher–Panfilov 2006 epicardial cells,
# monodomain with intra/extracellular conductivities (0.17, 0.019) and (0.62, 0.24) S/m along
# and across the fibers combined by harmonic mean (sigma_l = 0.1334, sigma_t = 0.0176 S/m),
# chi = 140 /mm, C_m = 1 uF/cm^2, a 50 000 uA/cm^3 stimulus for 2 ms in the corner cube
# [0, 1.5]^3 mm. Activation time: V crossing 0 mV. P1..P8 are the slab's corners, P8 the far one
# (20, 7, 3), P9 its centre. Published reproductions (VERIFICATION.md): P8 = 38.2 ms (dx 0.1-0.2,
# dt 0.005 ms), 38.8 ms (dt 0.01 ms), 43.2 ms (dx 0.1, dt 0.05), 55.8-56.0 ms (dx 0.5).
# The mesh: a structured grid of cubes of edge h, each split into six tetrahedra (P1, as the
# reproductions'); tetrahedra=0 gives trilinear hexahedra, whose front across the fibers is much
# slower at the same h (README: P8 63.6 ms at h = 0.5).
# electrophysiology.dt 0.05 ms: the work-precision suite's fastest run within 1 ms of both the
# published 38.2 ms and its finest run (dt 0.005 ms): P8 38.51 ms, 12x cheaper than dt 0.005 ms
# (tools/bench/results/REPORT.md); the tests that compare with dt = 0.01 ms tables set 1e-5.
name: niederer
mesh:
  geo: ../../meshes/slab.geo
  parameters: {Lx: 20, Ly: 7, Lz: 3, h: 0.2, tetrahedra: 1}
electrophysiology:
  cell_model: {type: ten_tusscher_2006_epi}
  conductivity:
    intracellular: {fiber: 0.17, sheet: 0.019, normal: 0.019}
    extracellular: {fiber: 0.62, sheet: 0.24, normal: 0.24}
  surface_to_volume: 140
  capacitance: 1.0
  dt: 5.0e-5
  theta: 0.5
  mass: consistent
  threshold: 0.0
  fibers: {f: [1, 0, 0], s: [0, 1, 0]}
  stimuli:
    - {box: {min: [0, 0, 0], max: [1.5, 1.5, 1.5]}, start: 0, duration: 0.002, current: 50000}
time:
  t_end: 0.07
  dt: 1.0e-4
  cell_integrator: rush_larsen
output:
  directory: out/niederer
  every: 100
  fields: [potential, activation_time]
probes:
  - {name: activation_P1, type: activation_time, point: [0, 0, 0]}
  - {name: activation_P2, type: activation_time, point: [0, 7, 0]}
  - {name: activation_P3, type: activation_time, point: [20, 0, 0]}
  - {name: activation_P4, type: activation_time, point: [20, 7, 0]}
  - {name: activation_P5, type: activation_time, point: [0, 0, 3]}
  - {name: activation_P6, type: activation_time, point: [0, 7, 3]}
  - {name: activation_P7, type: activation_time, point: [20, 0, 3]}
  - {name: activation_P8, type: activation_time, point: [20, 7, 3]}
  - {name: activation_P9, type: activation_time, point: [10, 3.5, 1.5]}

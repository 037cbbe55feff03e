# The porous heart driven by electrophysiology: configs/porous_heart.yaml with the prescribed
# activation replaced by monodomain EP (ten Tusscher 2006 cells, endocardial, mid-myocardial and
# epicardial across the wall, a fast endocardial layer) started by a stimulus at the apex, and
# the tension of Land et al. 2017 at the solid's quadrature points with the fibre stretch fed back
# (docs/electrophysiology.md: the stretch rate implicit in the mechanics' Newton). EP advances in
# steps of electrophysiology.dt inside each mechanics step. The epicardium rests on a spring with
# a dashpot (pericardium); the base slides in its plane.
# The same cells, tension and pericardium in a beat with the closed-loop circulation, from the
# unloaded reference of the heart imaged at end-diastole (soft incompressible tissue, no
# perfusion): configs/heart_circulation_electromechanics.yaml.
# Geometry: the idealised biventricle of meshes/biventricle.geo (no patient mesh here); h = 4 mm
# is the coarse quick run (~7k Tet4), h = 1.6 the full scene (~100k Tet4).
name: heart_electromechanics
mesh:
  geo: ../meshes/biventricle.geo
  parameters: {h: 4.0}
  order: 1
materials:
  - region: [myocardium, septum]   # one material; the septum is its own region (meshes/biventricle.geo)
    density: 1.0e-6                         # rho_s
    tissue:
      - {type: mooney_rivlin_isochoric, c1: 4000.0, c2: 0.0}
      - {type: viscous, eta: 0.035}
      - {type: volumetric_penalty, eps: 1.0e4, gamma: 1.0}
      - {type: active_fiber_stress}         # S = Ta f0 (x) f0, Ta from Land 2017 at each point
# Fibers "reconstructed from DTI": a synthetic diffusion tensor volume of this heart (1 mm voxels,
# 5 % noise, from the LDRB helix +60..-60 deg on the h = 1.6 mesh; one volume for every mesh size),
# made by tools/make_heart_fibers.sh (tools/run.sh and ctest run it) into meshes/generated/.
# The rule-based fibers instead: the commented line below (one line to switch).
fibers: {dti: ../meshes/generated/heart_dti_tensor.nii.gz, fa: ../meshes/generated/heart_dti_FA.nii.gz, fa_min: 0.1}
# fibers: {rule: ldrb, endo: [lv_endo, rv_endo], epi: epi, base: base, alpha_endo: 60, alpha_epi: -60}
electrophysiology:
  cell_model: {type: ten_tusscher_2006_epi}  # epicardial cells beyond the layers below
  # Across the wall by the LDRB transmural coordinate d (0 endocardium, 1 epicardium): endocardial
  # cells to d = 0.3, M cells to 0.7 (their longer action potential), then epicardial ones, as
  # configs/heart_activation.yaml.
  transmural: {endo: [lv_endo, rv_endo], epi: epi}
  transmural_cell_model:
    - {until: 0.3, type: ten_tusscher_2006_endo}
    - {until: 0.7, type: ten_tusscher_2006_mid}
  # Land 2017 with the paper's parameters but T_ref scaled, as k_Ta of the Nash-Panfilov tension
  # before it, to the seed's stiff tissue (c1 = 4 MPa): 500 kPa for the paper's 120.
  tension_model: {type: land_2017, T_ref: 500.0}   # stretch_feedback: true (the default)
  # Monodomain conductivities (S/m): 10x the Niederer benchmark's (0.1334, 0.0176), so that the
  # coarse mesh resolves the wave front (the last node activates at 53 ms at h = 4). A fast
  # endocardial layer (d < 0.1, 4x along and 10x across the fibres) stands in for the Purkinje
  # network. With the physiological conductivities the front needs its own finer mesh:
  # `refine: 2` (EP at 1 mm on the solid's 4 mm mesh, the solid's cost unchanged; the last node
  # at 108 ms; tools/bench/heart_ep_resolution.py, docs/electrophysiology.md).
  conductivity: {fiber: 1.334, sheet: 0.176, normal: 0.176}
  transmural_conductivity:
    - {until: 0.1, fiber: 5.336, sheet: 1.76, normal: 1.76}
  surface_to_volume: 140                    # 1/mm
  capacitance: 1.0                          # uF/cm^2
  dt: 5.0e-5                                # s: 20 EP steps per mechanics step
  stimuli:                                  # the apex, 2 ms
    - {box: {min: [-30, -30, -50], max: [30, 30, -36]}, start: 0.0, duration: 0.002, current: 50000}
solid:
  dynamics: inertia
perfusion:
  porosity: {type: neo_hooke, kappa: 1.0e3, eta: 0.0, phi0: 0.15}
  permeability: {type: isotropic, k0: 1.0e-5}
  fluid: {viscosity: 1.0e-4, density: 1.0e-6}
boundary_conditions:
  # Epicardium: zero fluid pressure and the pericardium as a spring with a dashpot along the
  # normal, t = -k (u.n) n - c (v.n) n (the Robin condition of cardiac models; k = 1 kPa/mm is the
  # order of the pericardial support in Pfaller et al. 2019, Biomech. Model. Mechanobiol. 18:503:
  # 0.1-10 kPa/mm; c = 0.02 kPa s/mm damps the spring in c/k = 20 ms). The base slides in its
  # plane z = 10 mm (u_z = 0), which holds the rigid motions the normal spring leaves free.
  - {surface: epi, type: spring, stiffness: 1.0, direction: normal, damping: 0.02}
  - {surface: base, type: dirichlet, components: [z]}
  - {surface: epi, type: fluid_pressure, value: 0.0}
  # Endocardia and base: traction-free and impervious (natural conditions, stated for readability).
  - {surface: lv_endo, type: impervious}
  - {surface: rv_endo, type: impervious}
  - {surface: base, type: impervious}
time: {t_end: 0.9, dt: 0.001, theta: 1.0, cell_integrator: rush_larsen}
solver:
  newton: {rtol: 1.0e-6, atol: 1.0e-8, max_iterations: 20, jacobian_reuse: 0.1}  # as the porous heart
  linear: {type: direct}
output:
  directory: out/heart_electromechanics
  every: 10
  compression: lz4   # as the porous heart
  fields: [displacement, pressure, porosity, darcy_flux, fibers, potential, activation_time, active_tension]
probes:
  - {name: lv_volume, type: cavity_volume, surface: lv_endo}
  - {name: rv_volume, type: cavity_volume, surface: rv_endo}
  - {name: p_max, type: pressure_max}
  - {name: p_min, type: pressure_min}
  - {name: p_septum, type: pressure, point: [23.0, 0.0, -10.0]}
  - {name: p_free_wall, type: pressure, point: [-23.0, 0.0, -10.0]}
  - {name: fluid_mass, type: fluid_mass}
  - {name: V_apex, type: potential, point: [0.0, 0.0, -43.0]}
  - {name: activation_septum, type: activation_time, point: [23.0, 0.0, -10.0]}
  - {name: activation_free_wall, type: activation_time, point: [-23.0, 0.0, -10.0]}

# The porous heart in the closed-loop circulation: configs/porous_heart.yaml (the seed's perfused
# tissue, Darcy flow through it, zero pore pressure on the epicardium) with its two cavities
# coupled to the closed loop of configs/heart_circulation.yaml instead of being traction-free:
# the pore pressure and the cavity pressures are unknowns of one Newton solve. The seed's
# activation law repeats every heartbeat (0.8 s); one beat. The seed's tissue is stiff: this heart
# ejects about 0.6 of its 41 mL (docs/circulation.md, tools/bench/heart_circulation.py).
name: porous_heart_circulation
mesh:
  geo: ../meshes/biventricle.geo
  parameters: {h: 4.0}
  order: 1
materials:
  - region: [myocardium, septum]   # one material; the septum is its own region (meshes/biventricle.geo)
    density: 1.0e-6                         # rho_s
    activation: {type: seed_active_stress, sigma0: 400.0, u_max: 5.0, u_min: -30.0, period: 0.8}
    tissue:
      - {type: mooney_rivlin_isochoric, c1: 4000.0, c2: 0.0}
      - {type: viscous, eta: 0.035}
      - {type: volumetric_penalty, eps: 1.0e4, gamma: 1.0}
      - {type: active_fiber_stress}         # S = sigma_a f0 (x) f0, sigma_a from the activation
# Fibers "reconstructed from DTI": a synthetic diffusion tensor volume of this heart (1 mm voxels,
# 5 % noise, from the LDRB helix +60..-60 deg on the h = 1.6 mesh; one volume for every mesh size),
# made by tools/make_heart_fibers.sh (tools/run.sh and ctest run it) into meshes/generated/.
# The rule-based fibers instead: the commented line below (one line to switch).
fibers: {dti: ../meshes/generated/heart_dti_tensor.nii.gz, fa: ../meshes/generated/heart_dti_FA.nii.gz, fa_min: 0.1}
# fibers: {rule: ldrb, endo: [lv_endo, rv_endo], epi: epi, base: base, alpha_endo: 60, alpha_epi: -60}
solid:
  dynamics: inertia
perfusion:
  porosity: {type: neo_hooke, kappa: 1.0e3, eta: 0.0, phi0: 0.15}
  permeability: {type: isotropic, k0: 1.0e-5}
  fluid: {viscosity: 1.0e-4, density: 1.0e-6}
boundary_conditions:
  # Epicardium: zero fluid pressure and a spring restricting its motion. The reference gives no
  # stiffness: 1 kPa/mm is the order of the pericardial support used in ventricular models
  # (e.g. Pfaller et al. 2019, Biomech. Model. Mechanobiol. 18:503: 0.1-10 kPa/mm).
  - {surface: epi, type: spring, stiffness: 1.0}
  - {surface: epi, type: fluid_pressure, value: 0.0}
  # Endocardia (loaded by the cavity pressures) and base: impervious (natural conditions).
  - {surface: lv_endo, type: impervious}
  - {surface: rv_endo, type: impervious}
  - {surface: base, type: impervious}
circulation:
  model: {type: closed_loop_regazzoni, T_HB: 0.8}
  cavities:
    lv: {surface: lv_endo}
    rv: {surface: rv_endo}
  preload: {duration: 0.1, pressures: {lv: 1.0, rv: 0.5}}
time: {t_end: 0.8, dt: 0.001, theta: 1.0}
solver:   # as configs/porous_heart.yaml (its comments give the reasons)
  newton: {rtol: 1.0e-6, atol: 1.0e-8, max_iterations: 20, jacobian_reuse: 0.1}
  linear: {type: direct}
output:
  directory: out/porous_heart_circulation
  every: 10
  compression: lz4   # 20x faster to write than zlib, files 1.15x larger (ParaView reads both)
  fields: [displacement, pressure, porosity, darcy_flux, fluid_content, active_tension, fibers, J]
probes:
  - {name: p_lv, type: circulation_state, state: p_lv}
  - {name: p_rv, type: circulation_state, state: p_rv}
  - {name: V_lv, type: cavity_volume, surface: lv_endo}
  - {name: V_rv, type: cavity_volume, surface: rv_endo}
  - {name: p_ar_sys, type: circulation_state, state: p_ar_sys}
  - {name: blood, type: blood_volume}
  - {name: p_max, type: pressure_max}
  - {name: p_min, type: pressure_min}
  - {name: p_max_septum, type: pressure_max, region: septum}    # the septum region's highest pressure
  - {name: p_max_rest, type: pressure_max, region: myocardium}  # the rest of the tissue's
  - {name: p_septum, type: pressure, point: [23.0, 0.0, -10.0]}
  - {name: p_free_wall, type: pressure, point: [-23.0, 0.0, -10.0]}
  - {name: fluid_mass, type: fluid_mass}
  - {name: sigma_a, type: active_tension, region: myocardium}

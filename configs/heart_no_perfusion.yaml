# The porous heart without perfusion: configs/porous_heart.yaml with the perfusion block (and the
# fluid conditions, fields and probes that need it) removed. The scene then allocates no pressure
# field and assembles no Darcy terms (summary.json: fields, dofs, stages).
# Geometry: the idealised biventricle of meshes/biventricle.geo (no patient mesh here); h = 4 mm
# is the coarse quick run (~7k Tet4), h = 1.6 the full scene (~100k Tet4).
name: heart_no_perfusion
mesh:
  geo: ../meshes/biventricle.geo
  parameters: {h: 4.0}
  order: 1
materials:
  - region: [myocardium, septum]   # one material; the septum is its own region (meshes/biventricle.geo)
    density: 1.0e-6                         # rho_s
    activation: {type: seed_active_stress, sigma0: 400.0, u_max: 5.0, u_min: -30.0}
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
boundary_conditions:
  # Epicardium: the porous heart's spring (1 kPa/mm); endocardia and base traction-free.
  - {surface: epi, type: spring, stiffness: 1.0}
time: {t_end: 0.9, dt: 0.001, theta: 1.0}
solver:
  newton: {rtol: 1.0e-6, atol: 1.0e-8, max_iterations: 20, jacobian_reuse: 0.1}  # as the porous heart
  linear: {type: direct}
output:
  directory: out/heart_no_perfusion
  every: 10
  compression: lz4   # as the porous heart
  fields: [displacement, fibers, J, cauchy_stress]
probes:
  - {name: lv_volume, type: cavity_volume, surface: lv_endo}
  - {name: rv_volume, type: cavity_volume, surface: rv_endo}
  - {name: sigma_a, type: active_tension, region: myocardium}

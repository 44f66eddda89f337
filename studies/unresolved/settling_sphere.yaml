# A settling sphere: one sphere (d = 100 µm, ρ_p = 3000 kg/m³) released at rest in a quiescent fluid (ρ = 10 kg/m³,
# μ = 1e-4 Pa s, so ν = 1e-5 m²/s), the particle and fluid of CFDEMcoupling's settlingTestMPI tutorial, in a small
# box of walls with cells of 4 particle diameters.
# Run:  clumpflow unresolved studies/unresolved/settling_sphere.yaml   (5000 fluid steps; see docs/unresolved.md, "Cost")
# Schema: docs/unresolved_scene.md. SI units.
#
# Expected (Schiller-Naumann with buoyancy, single sphere, no wall hindrance): terminal velocity v_t = 0.1373 m/s at
# Re_t = ρ v_t d / μ = 1.37; Stokes response time τ_p = ρ_p d² / (18 μ) = 16.7 ms, so after 0.05 s the sphere
# has 98 % of v_t and has fallen 5.1 mm. The box is 8 mm tall so that it is still 2 mm above the floor then (a
# 2 mm tall box would stop it at ~0.02 s, before it is near v_t). The box's width, 12 d, is not resolved by 3 cells: the
# unresolved drag knows no wall hindrance.

fluid:
  density: 10                  # ρ_f, kg/m³
  viscosity: 1.0e-4            # μ, Pa s (dynamic)

grid:                          # 3 × 3 × 20 cells of 0.4 mm = 4 d
  x: {low: 0, high: 1.2e-3, cells: 3}
  y: {low: 0, high: 1.2e-3, cells: 3}
  z: {low: 0, high: 8.0e-3, cells: 20}

boundaries:                    # a closed box: no-slip walls at rest on every side
  x-: {type: wall}
  x+: {type: wall}
  y-: {type: wall}
  y+: {type: wall}
  z-: {type: wall}
  z+: {type: wall}

dem:                           # a `clumpflow dem` scene (docs/dem_scene.md); its gravity is the fluid's too
  materials:
    particle:
      youngs_modulus: 5.0e6    # Pa, soft as in the tutorial's LIGGGHTS input
      poisson_ratio: 0.45
      density: 3000            # kg/m³
      restitution: 0.3
      friction: 0.5
    wall:
      youngs_modulus: rigid
      poisson_ratio: 0.45
      restitution: 0.3
      friction: 0.5
  templates:
    sphere:
      diameter: 1.0e-4         # m
      material: particle
  walls:
    box:
      type: box                # the same box as the grid
      low: [0, 0, 0]
      high: [1.2e-3, 1.2e-3, 8.0e-3]
      material: wall
  insertion:
    - template: sphere         # one sphere, its centre at (0.6, 0.6, 7.4) mm (a cell centre) to within 0.1 µm
      count: 1
      region: {low: [0.5499e-3, 0.5499e-3, 7.3499e-3], high: [0.6501e-3, 0.6501e-3, 7.4501e-3]}
      random_orientation: false
  gravity: [0, 0, -9.81]
  time:
    step: 1.0e-6               # s: 0.14 of the Rayleigh time, 0.06 of the Hertz time at 0.2 m/s
    impact_velocity: 0.2       # m/s, above v_t (the sphere meets no wall before the end)
    end: 0.05                  # s: 50 000 DEM steps, 5 000 fluid steps
    output_interval: 1.0e-3    # s between particle snapshots (and probe rows: output.probes is not set)
    checkpoint_interval: 0.01

coupling:
  model: A                     # -ε∇p in the fluid, -V∇p (buoyancy here) on the particle
  interval: 10                 # DEM steps per fluid step: fluid dt = 1e-5 s
  implicit_drag: true
  drag:
    law: schiller-naumann      # c_D = 24/Re (1 + 0.15 Re^0.687)
    voidage_correction: false  # a single sphere: ε ≈ 0.992 in its cell, no hindered-settling factor
  voidage:
    method: divided
    minimum: 0.1

output:
  fields: 0.01                 # s between field outputs (velocity, pressure, ε, exchange force)

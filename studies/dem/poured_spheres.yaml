# Poured spheres: 200 glass beads (d = 2 mm) fall under gravity into an open-topped box and settle.
# Run:  clumpflow dem studies/dem/poured_spheres.yaml      (output in studies/dem/poured_spheres_output/)
# View: open poured_spheres_output/particles.xdmf in ParaView, apply Glyph (type Sphere, Scale Array "radius",
#       Scale Factor 2: ParaView's glyph sphere has radius 0.5, so each glyph then has the sphere's radius).
# Schema: docs/dem_scene.md. SI units.

materials:
  glass:
    youngs_modulus: 5.0e7      # Pa; glass is ~6e10, softened as is usual in DEM (longer contacts, larger dt)
    poisson_ratio: 0.25
    density: 2500              # kg/m^3
    restitution: 0.5           # e in (0, 1]
    friction: 0.4              # sliding mu
    rolling_friction: 0.01     # mu_r (used when contact.rolling is cdt or epsd2)
  steel:
    youngs_modulus: rigid      # the walls do not deform (E = infinity)
    poisson_ratio: 0.3
    restitution: 0.5
    friction: 0.3

material_pairs:                # override e, mu, mu_r of one pair (default: the mean of the two materials)
  - materials: [glass, steel]
    restitution: 0.6

templates:
  bead:
    diameter: 2.0e-3           # a single sphere, m
    material: glass

walls:
  container:
    type: box                  # six inward planes; 'open' leaves faces out
    low: [0.0, 0.0, 0.0]
    high: [0.02, 0.02, 0.06]
    open: [z+]
    material: steel

insertion:
  - template: bead
    count: 200
    region: {low: [0.0, 0.0, 0.01], high: [0.02, 0.02, 0.06]}
    seed: 1                    # same seed, same packing
    random_orientation: true
    velocity: [0.0, 0.0, 0.0]

gravity: [0.0, 0.0, -9.81]

contact:
  rolling: cdt                 # none | cdt | epsd2
  limit_normal_force: false
  tangential_damping: true

time:
  step: {rayleigh_fraction: 0.03} # or a value in s, e.g. step: 1.0e-6 (~80 steps per contact here)
  impact_velocity: 1.1         # m/s, the fastest expected impact (free fall from 6 cm), for the Hertz-time check
  end: 0.3
  output_interval: 0.01
  checkpoint_interval: 0.05
  force: false                 # true runs even when dt is above 20 % of the Rayleigh or 10 % of the Hertz time

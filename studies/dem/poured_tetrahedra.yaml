# Poured clumps: 60 tetrahedral 4-sphere clumps (spheres of 1 mm diameter, studies/clumps/tetrahedron_4spheres.txt)
# fall into a cylindrical container with a flat floor, with elastic-plastic (EPSD2) rolling resistance.
# Run:  clumpflow dem studies/dem/poured_tetrahedra.yaml
# View: poured_tetrahedra_output/particles.xdmf in ParaView, Glyph (Sphere, Scale Array "radius", Scale Factor 2):
#       every sphere of every clump.
# Schema: docs/dem_scene.md. SI units.

materials:
  plastic:
    youngs_modulus: 1.0e7
    poisson_ratio: 0.35
    density: 1100
    restitution: 0.4
    friction: 0.5
    rolling_friction: 0.05
  wall:
    youngs_modulus: rigid
    poisson_ratio: 0.3
    restitution: 0.4
    friction: 0.4

templates:
  tetrahedron:
    clump: ../clumps/tetrahedron_4spheres.txt   # a clump file, relative to this scene (text 'x y z r' or YAML)
    material: plastic

walls:
  floor:
    type: plane
    point: [0.0, 0.0, 0.0]
    normal: [0.0, 0.0, 1.0]    # towards the particles (normalised if not unit)
    material: wall
  drum:
    type: cylinder
    axis_point: [0.0, 0.0, 0.0]
    axis_direction: [0.0, 0.0, 1.0]
    radius: 0.006
    particles: inside          # inside: a container; outside: a rod
    axial_range: [0.0, 0.04]   # m along the axis from axis_point (default: infinite)
    material: wall

insertion:
  - template: tetrahedron
    count: 60
    region: {low: [-0.004, -0.004, 0.004], high: [0.004, 0.004, 0.03]}
    seed: 7
    random_orientation: true

gravity: [0.0, 0.0, -9.81]

contact:
  rolling: epsd2

time:
  step: 2.0e-6
  impact_velocity: 0.8
  end: 0.15
  output_interval: 0.005
  checkpoint_interval: 0.05

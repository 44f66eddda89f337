# Resolved references for the 4-sphere tetrahedron over angles of attack at Re = 10 and 100
# (`clumpflow study aoa-sweep studies/aoa_sweep/tetrahedron.yaml -o build/studies/aoa_tetrahedron`).
# D/h = 12 on d_V in PetIBM's sphere domain [-5, 10] x [-5, 5]^2 d_V: for the sphere there, D/h 12 is +2.8 %
# (Re 100) and +2.7 % (Re 20) above the references, ~1 % of it the domain (docs/validation.md). About 4 minutes
# per case on one core. Re = 1 needs the wider domain of tetrahedron_re1.yaml.
scene:
  body: {clump: ../clumps/tetrahedron_4spheres.txt}
  domain: {upstream: 5, downstream: 10, lateral: 5}
  resolution: 12
  end: {mode: steady, max_time: 40, tolerance: 5.0e-4, check_interval: 2}
sweep:
  reynolds: [10, 100]
  angles: [0, 15, 30, 45, 60, 75, 90]

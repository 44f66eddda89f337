# Resolved references for the 4-sphere tetrahedron over angles of attack at Re = 1
# (`clumpflow study aoa-sweep studies/aoa_sweep/tetrahedron_re1.yaml -o build/studies/aoa_tetrahedron_re1`).
# At Re 1 the disturbance decays slowly, so the sphere drag-curve study's wide domain [-15, 30] x [-15, 15]^2 d_V,
# stretched 1.2 outside the uniform box (the sphere there at D/h 8: +4.7 %, docs/validation.md). D/h = 12 on d_V,
# about 10 minutes per case on one core.
scene:
  body: {clump: ../clumps/tetrahedron_4spheres.txt}
  domain: {upstream: 15, downstream: 30, lateral: 15, stretch_ratio: 1.2}
  resolution: 12
  end: {mode: steady, max_time: 40, tolerance: 5.0e-4, check_interval: 2}
sweep:
  reynolds: [1]
  angles: [0, 15, 30, 45, 60, 75, 90]

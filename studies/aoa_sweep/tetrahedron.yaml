# Resolved references for the 4-sphere tetrahedron over angles of attack at Re = 1, 10 and 100
# (`clumpflow study aoa-sweep studies/aoa_sweep/tetrahedron.yaml`, under `mpiexec -n 2` for two ranks).
# D/h = 12 in the compact domain: about 10-30 minutes per case on 2 cores; the table is aoa_table.csv/.h5.
scene:
  body: {clump: ../clumps/tetrahedron_4spheres.txt}
  domain: {upstream: 3, downstream: 6, lateral: 3}
  resolution: 12
  end: {mode: steady, max_time: 40, tolerance: 1.0e-3, check_interval: 2}
sweep:
  reynolds: [1, 10, 100]
  angles: [0, 15, 30, 45, 60, 75, 90]

# Low-Re per-step cost: the broadside prolate spheroid (a/r = 2) of studies/stokes_spheroid in its narrowest box
# (half-width 4 d_V, stretching 1.2), D/h 8, dt 0.0125 d_V/U as in that study: nu dt/h^2 = 8, so the viscous solve
# is Poisson-like (GMRES + GAMG) and costs more than the projection. 40 steps; run it with bench/ibm/run_step_cost.
body:
  shape: {type: spheroid, equatorial_radius: 0.5, polar_semi_axis: 1.0}
flow: {reynolds: 0.1, angle: 90}
domain: {upstream: 4, downstream: 4, lateral: 4, stretch_ratio: 1.2}
resolution: 8
time: {cfl: 0.1}
end: {mode: steady, max_time: 0.5}

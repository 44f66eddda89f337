# The PetIBM sphere set-up of issue 3 for the speed comparison: D = 1, Re = 100, h = D/16,
# domain [-5, 10] x [-5, 5]^2, stretching 1.1 outside a uniform box 0.25 D beyond the sphere.
# 40 steps (t = 1 at CFL 0.4) are enough for per-step figures; run it with bench/ibm/run_petibm_comparison.
body:
  sphere: {diameter: 1}
flow:
  reynolds: 100
domain: {upstream: 5, downstream: 10, lateral: 5, margin: 0.25, stretch_ratio: 1.1}
resolution: 16
time: {cfl: 0.4}
end: {mode: steady, max_time: 1.0}

#!/usr/bin/python3
"""The resolved run gives the same forces on 1 and 2 MPI ranks (issue 3): a clump at an angle, Re = 20, a coarse
grid, 20 steps, with tight solver tolerances (pressure 1e-10, viscous 1e-12). The decomposition changes only the
order of floating-point sums and GAMG's aggregates, so the coefficients may differ by the solver tolerance
propagated over 20 steps: 1e-9 relative is asserted (measured: 1e-13). Usage: ibm_ranks_agree.py CLUMPFLOW MPIEXEC WORKDIR"""
import json
import os
import shutil
import subprocess
import sys

binary, mpiexec, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
with open(os.path.join(work, "clump.txt"), "w") as f:
    f.write("0 0 0 0.5\n0.6 0.2 0 0.4\n")
with open(os.path.join(work, "scene.yaml"), "w") as f:
    f.write("body: {clump: clump.txt}\nflow: {reynolds: 20, angle: 30}\n"
            "domain: {upstream: 2.5, downstream: 4, lateral: 2.5}\nresolution: 6\nend: {max_time: 1.2}\n")
options = ["-ibm_pressure_ksp_rtol", "1e-10", "-ibm_velocity_ksp_rtol", "1e-12"]
results = {}
for ranks in (1, 2):
    out = os.path.join(work, f"ranks{ranks}")
    subprocess.run([mpiexec, "-n", str(ranks), "--oversubscribe", binary, "ibm", os.path.join(work, "scene.yaml"), "-o", out, "--quiet", *options],
                   check=True)
    with open(os.path.join(out, "summary.json")) as f:
        results[ranks] = json.load(f)["results"]["last_step"]
failed = False
for key in ("c_d", "c_l_y", "c_t_z"):
    a, b = results[1][key], results[2][key]
    difference = abs(a - b) / abs(a)
    print(f"{key}: 1 rank {a:.12g}, 2 ranks {b:.12g}, relative difference {difference:.2e}")
    failed |= difference > 1e-9
sys.exit(1 if failed else 0)

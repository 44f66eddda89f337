# SPDX-License-Identifier: BSD-3-Clause
"""One timed `clumpflow ibm` run for the bench scripts beside this file (run_step_cost, run_petibm_comparison)."""
import json
import os
import shutil
import subprocess


def run_once(binary, scene, ranks, out, petsc_options=()):
    """Runs `binary ibm scene -o out --quiet` on `ranks` MPI ranks into a fresh `out` and returns its summary.json.
    The folder is removed first rather than passing --overwrite, which binaries older than the run layer lack."""
    shutil.rmtree(out, ignore_errors=True)
    command = ["mpiexec", "-n", str(ranks)] + (["--allow-run-as-root"] if os.geteuid() == 0 else [])
    if ranks == 1:  # Open MPI binds a lone rank to core 0, which another job may be using
        command += ["--bind-to", "none"]
    command += [binary, "ibm", scene, "-o", out, "--quiet", *petsc_options]
    subprocess.run(command, check=True, stderr=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)

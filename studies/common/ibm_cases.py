"""Shared pieces of the resolved-run studies: write a scene, run `clumpflow ibm` under mpiexec unless the case
finished before (so a killed study resumes, a killed case from its checkpoint), and read its summary."""
import argparse
import json
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULT_BINARY = os.path.join(ROOT, "build", "clumpflow")


def sphere_study_arguments(description, subset_option, subset_help):
    """The command line shared by the sphere studies (output folder shared too: their common cases run once);
    returns the parsed arguments and the study.json beside the calling script."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--binary", default=DEFAULT_BINARY)
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--output", default=os.path.join(ROOT, "build", "studies", "sphere"))
    parser.add_argument("--only-report", action="store_true", help="tabulate finished cases, run nothing")
    parser.add_argument(subset_option, help=subset_help)
    parser.add_argument("--resolutions", help="comma-separated subset of the resolutions to run (default: all)")
    parser.add_argument("--check", action="store_true", help="exit 1 if the targets of study.json 'check' are missed")
    return parser.parse_args()


def finished_summary(folder):
    """The summary.json of a case that converged or ran to max_time, else None."""
    try:
        with open(os.path.join(folder, "summary.json")) as f:
            summary = json.load(f)
        return summary if summary["status"] in ("converged", "max_time_reached") else None
    except (OSError, ValueError, KeyError):
        return None


def mpiexec_command(ranks):
    """The mpiexec prefix of a study's runs on `ranks` ranks."""
    command = ["mpiexec", "-n", str(ranks)]
    if ranks == 1:  # Open MPI binds a lone rank to core 0: two one-rank studies side by side would share it
        command += ["--bind-to", "none"]
    if os.geteuid() == 0:
        command.append("--allow-run-as-root")
    return command


def run_case(output, name, scene_text, binary=DEFAULT_BINARY, ranks=2, petsc_options=(), run=True):
    """Runs one case into output/name (scene written to output/name.yaml) unless it finished, resuming it from its
    checkpoint if a run of it was killed (same number of ranks); returns its summary or None."""
    folder = os.path.join(output, name)
    summary = finished_summary(folder)
    if summary is None and run:
        os.makedirs(output, exist_ok=True)
        scene = os.path.join(output, name + ".yaml")
        with open(scene, "w") as f:
            f.write(scene_text)
        command = mpiexec_command(ranks) + [binary, "ibm", scene, "-o", folder, "--quiet", *petsc_options]
        resuming = os.path.exists(os.path.join(folder, "checkpoint.h5"))  # a case killed part way continues from its checkpoint
        if resuming:
            command.append("--resume")
        print("resuming" if resuming else "running", name, flush=True)
        subprocess.run(command, check=False)
        summary = finished_summary(folder)
    return summary


def domain_block(upstream, downstream, lateral, stretch_ratio):
    return f"domain: {{upstream: {upstream}, downstream: {downstream}, lateral: {lateral}, stretch_ratio: {stretch_ratio}}}\n"


def check_status(failures, finished, expected, unconverged=()):
    """--check outcome: prints each failure (missing cases, and cases that ran to max_time without meeting their
    end criterion) and returns the exit status (1 if any)."""
    if finished < expected:
        failures = failures + [f"only {finished} of {expected} cases finished"]
    failures = failures + [f"{name}: reached max_time before its end criterion was met" for name in unconverged]
    for failure in failures:
        print("CHECK FAILED:", failure)
    return 1 if failures else 0

#!/usr/bin/python3
"""Stokes-regime validation of the resolved solver (issue 3): a sphere and a prolate spheroid (a/r = 2) at
Re = 0.1 (on d_V), the spheroid axial (0 deg) and broadside (90 deg), each in two cubic domains of half-width L.
The wall effect of a finite box falls off as d_V/L (Stokes), so c(L -> inf) = (L2 c2 - L1 c1)/(L2 - L1).
Checks: the sphere against Oseen, c_D Re/24 = 1 + 3 Re/16 (drag_formulas.md 1.1); the spheroid through
K = c_D(spheroid)/c_D(sphere) at the same Re, grid and domains against the exact Stokes resistance of
spheroid_stokes_resistance.csv (normalised on the volume-equivalent sphere), which removes most of the
confinement and of the O(Re) inertia common to both bodies. Finished cases are skipped (resumable).
--check exits 1 when an extrapolated value is more than --tolerance from its reference."""
import argparse
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "common"))
from ibm_cases import DEFAULT_BINARY, ROOT, check_status, domain_block, run_case  # noqa: E402

REYNOLDS = 0.1
ASPECT = 2.0  # polar / equatorial semi-axis
BODIES = {
    "sphere": "  sphere: {diameter: 1}\n",
    "spheroid": f"  shape: {{type: spheroid, equatorial_radius: 0.5, polar_semi_axis: {0.5 * ASPECT}}}\n",
}
CASES = [("sphere", 0), ("spheroid", 0), ("spheroid", 90)]


def exact_resistance():
    path = os.path.join(os.path.dirname(ROOT), "shared", "references", "spheroid_stokes_resistance.csv")
    with open(path) as f:
        for row in csv.DictReader(f):
            if abs(float(row["aspect_ratio_polar_over_equatorial"]) - ASPECT) < 1e-9:
                return {0: float(row["K_axial"]), 90: float(row["K_transverse"])}
    raise SystemExit(f"{path}: no row for aspect ratio {ASPECT}")


def scene(body, angle, half_width, resolution, max_time):
    return (f"body:\n{BODIES[body]}flow: {{reynolds: {REYNOLDS}, angle: {angle}}}\n"
            + domain_block(half_width, half_width, half_width, 1.2)
            + f"resolution: {resolution}\nend: {{mode: steady, max_time: {max_time}, tolerance: 5.0e-4, check_interval: 0.5}}\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--binary", default=DEFAULT_BINARY)
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--resolution", type=int, default=8)
    parser.add_argument("--widths", default="4,6", help="two domain half-widths in d_V")
    parser.add_argument("--output", default=os.path.join(ROOT, "build", "studies", "stokes_spheroid"))
    parser.add_argument("--tolerance", type=float, default=0.05)
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    widths = [float(w) for w in args.widths.split(",")]
    results = {}
    print(f"{'case':>22} {'L':>4} {'cells':>8} {'steps':>6} {'wall s':>7} {'c_D':>9} {'c_D (CV)':>9}")
    for body, angle in CASES:
        for width in widths:
            name = f"{body}_{angle}_L{width:g}_h{args.resolution}"
            # steady after a few viscous times L^2/nu = L^2 Re
            s = run_case(args.output, name, scene(body, angle, width, args.resolution, max_time=max(4.0, 1.5 * width * width * REYNOLDS * 10)),
                         args.binary, args.ranks)
            if s is None:
                print(f"{name}: did not finish")
                continue
            cd = s["results"]["c_d"]["value"]
            results[(body, angle, width)] = cd
            print(f"{name:>22} {width:4g} {s['grid']['cells']:8d} {s['run']['steps']:6d} {s['run']['wall_seconds']:7.0f} {cd:9.3f} "
                  f"{s['results']['control_volume_last_step']['c_d']:9.3f}")
    l1, l2 = widths
    def extrapolate(key):
        c1, c2 = results.get((*key, l1)), results.get((*key, l2))
        return None if c1 is None or c2 is None else (l2 * c2 - l1 * c1) / (l2 - l1)
    failures = []
    sphere = extrapolate(("sphere", 0))
    if sphere is not None:
        oseen = (24 / REYNOLDS) * (1 + 3 * REYNOLDS / 16)
        error = sphere / oseen - 1
        print(f"sphere: c_D(L->inf) = {sphere:.2f}, Oseen {oseen:.2f}: {100 * error:+.2f}%")
        if abs(error) > args.tolerance:
            failures.append(f"sphere {100 * error:+.2f}%")
    exact = exact_resistance()
    for angle in (0, 90):
        ratios = []
        for width in widths:
            if ("spheroid", angle, width) in results and ("sphere", 0, width) in results:
                ratios.append(results[("spheroid", angle, width)] / results[("sphere", 0, width)])
        spheroid = extrapolate(("spheroid", angle))
        if spheroid is not None and sphere is not None:
            k = spheroid / sphere
            error = k / exact[angle] - 1
            print(f"spheroid a/r = {ASPECT:g} at {angle:>2} deg: K = {k:.4f} (same-domain ratios {', '.join(f'{r:.4f}' for r in ratios)}), "
                  f"exact Stokes {exact[angle]:.4f}: {100 * error:+.2f}%")
            if abs(error) > args.tolerance:
                failures.append(f"spheroid {angle} deg {100 * error:+.2f}%")
    if args.check:
        return check_status(failures, len(results), len(CASES) * len(widths))
    return 0


if __name__ == "__main__":
    sys.exit(main())

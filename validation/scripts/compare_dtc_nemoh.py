#!/usr/bin/env python3
"""Compare a hydroflex DTC result (radiation or diffraction, zero speed) with the NEMOH v3 reference
in ../shared/validation/dtc_nemoh_zero_speed.csv (fine_2464_eps1e-4 rows; its difference to the
coarse mesh is NEMOH's own uncertainty). Prints one line per frequency and quantity with the
relative difference; the numbers go to docs/validation.md.

Usage: /usr/bin/python3 validation/scripts/compare_dtc_nemoh.py RESULTS.nc [--heading head|follow]
"""
import argparse
import csv
import math
import os
import sys

import netCDF4
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = os.path.join(HERE, "..", "..", "..", "shared", "validation", "dtc_nemoh_zero_speed.csv")


def read_reference(mesh):
    rows = []
    with open(REFERENCE) as f:
        lines = [line for line in f if not line.startswith("#")]
    for row in csv.DictReader(lines):
        if row["mesh"] == mesh:
            rows.append({k: (float(v) if k != "mesh" else v) for k, v in row.items()})
    return rows


def interpolate(rows, key, omega):
    x = np.array([r["omega_rad_s"] for r in rows])
    y = np.array([r[key] for r in rows])
    return float(np.interp(omega, x, y))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results")
    parser.add_argument("--heading", choices=["head", "follow"], default="head")
    args = parser.parse_args()
    if not os.path.exists(REFERENCE):
        sys.exit(f"missing reference file {REFERENCE}")
    fine = read_reference("fine_2464_eps1e-4")
    coarse = read_reference("coarse_1280_eps1e-4")
    ds = netCDF4.Dataset(args.results)
    omega = np.asarray(ds["omega"][:])
    dofs = [str(s) for s in ds["dof"][:]] if "dof" in ds.variables else [str(s) for s in ds["dof_i"][:]]
    index = {name: i for i, name in enumerate(dofs)}
    number = {"surge": 1, "heave": 3, "pitch": 5}
    print(f"# {args.results}: reference_x = {float(ds['reference_x'][...]) if 'reference_x' in ds.variables else float('nan'):.6f} m (NEMOH 2.929989)")
    if "added_mass" in ds.variables:
        a = np.asarray(ds["added_mass"][:])
        b = np.asarray(ds["radiation_damping"][:])
        for w, om in enumerate(omega):
            if om < 1.99 or om > 8.01:
                continue
            for i_name, j_name in [("surge", "surge"), ("heave", "heave"), ("pitch", "pitch"), ("heave", "pitch"), ("pitch", "heave")]:
                if i_name not in index or j_name not in index:
                    continue
                tag = f"{number[i_name]}{number[j_name]}"
                for label, arr in (("A", a), ("B", b)):
                    ours = arr[w, index[i_name], index[j_name]]
                    ref = interpolate(fine, label + tag, om)
                    unc = abs(ref - interpolate(coarse, label + tag, om))
                    print(f"omega {om:5.2f} {label}{tag}: ours {ours:12.5g} NEMOH {ref:12.5g} diff {100 * (ours / ref - 1):+7.2f} % (NEMOH mesh spread {100 * unc / abs(ref):.2f} %)")
    if "exciting_force_magnitude" in ds.variables:
        mag = np.asarray(ds["exciting_force_magnitude"][:])
        phase = np.asarray(ds["exciting_force_phase"][:])
        for w, om in enumerate(omega):
            for name in ("surge", "heave", "pitch"):
                if name not in index or (name == "surge" and args.heading == "follow"):
                    continue
                key = f"F{number[name]}_{args.heading}"
                ref = interpolate(fine, key + "_abs", om)
                unc = abs(ref - interpolate(coarse, key + "_abs", om))
                # NEMOH: F = |F| cos(ωt − phase); ours F = |X| cos(ωt + arg X).
                ref_phase = -math.radians(interpolate(fine, key + "_phase_deg", om))
                ours = mag[w, index[name]]
                dphi = (phase[w, index[name]] - ref_phase + math.pi) % (2 * math.pi) - math.pi
                print(f"omega {om:5.2f} |{key}|: ours {ours:12.5g} NEMOH {ref:12.5g} diff {100 * (ours / ref - 1):+7.2f} % (NEMOH mesh spread {100 * unc / ref:.2f} %), phase diff {math.degrees(dphi):+7.2f} deg")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Compare a `case: hydroelastic` run of the ISSC 2021 6750 TEU model (examples/hydroelastic_6750teu*.yaml)
with the tank: first harmonics of heave/A, pitch/kA and VBM_4/A at the S4/S5 joint over the last
periods of the run, against validation/issc2021_6750teu/measured_motions_vbm.csv (one run); and the
hogging and sagging peaks of VBM_4 and their ratio sag/hog (the steepness trend of SOURCE.md), of a
mean + 5 harmonics fit at the wave frequency as the tank's (the girder's vibration left out).

  /usr/bin/python3 validation/scripts/compare_issc2021_6750teu_hydroelastic.py out/hydroelastic_6750teu/results.nc --run 179

Prints the numbers and the relative differences; no pass/fail (docs/validation.md says why)."""
import argparse
import math
import os

import numpy as np
import yaml

from compare_common import HERE, number, open_results, read_table


def first_harmonic(time, values, omega, periods):
    """|a cos ωt + b sin ωt| of a least-squares fit with a constant and a drift over the last periods."""
    sel = time > time[-1] - periods * 2.0 * math.pi / omega
    t = time[sel]
    design = np.column_stack([np.cos(omega * t), np.sin(omega * t), np.ones(t.size), t])
    c = np.linalg.lstsq(design, np.asarray(values)[sel], rcond=None)[0]
    return math.hypot(c[0], c[1])


def harmonic_peaks(time, values, omega, periods, harmonics=5):
    """(max, min) of a least-squares fit of a mean and `harmonics` harmonics of ω over the last periods."""
    sel = time > time[-1] - periods * 2.0 * math.pi / omega
    t = time[sel]
    columns = [np.ones(t.size)]
    for n in range(1, harmonics + 1):
        columns += [np.cos(n * omega * t), np.sin(n * omega * t)]
    design = np.column_stack(columns)
    c = np.linalg.lstsq(design, np.asarray(values)[sel], rcond=None)[0]
    fine = np.linspace(0.0, 2.0 * math.pi / omega, 721)
    fit = c[0] + sum(c[2 * n - 1] * np.cos(n * omega * fine) + c[2 * n] * np.sin(n * omega * fine)
                     for n in range(1, harmonics + 1))
    return float(fit.max()), float(fit.min())


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results")
    parser.add_argument("--run", default="179", help="tank run of measured_motions_vbm.csv (default 179)")
    parser.add_argument("--periods", type=float, default=6.0, help="fit window, wave periods (default 6)")
    args = parser.parse_args()
    table = read_table(os.path.join(HERE, "..", "issc2021_6750teu", "measured_motions_vbm.csv"))
    row = next((r for r in table if r["run"] == args.run), None)
    if row is None:
        raise SystemExit(f"run {args.run} is not in measured_motions_vbm.csv")
    ds = open_results(args.results)
    time = np.asarray(ds["time"][:], dtype=float)
    case = yaml.safe_load(ds.getncattr("case_text"))  # the resolved case of the run
    omega = 2.0 * math.pi / float(case["waves"]["period"])
    amplitude = 0.5 * float(case["waves"]["height"])
    lam = 2.0 * math.pi * 9.81 / omega ** 2
    k = 2.0 * math.pi / lam
    heave = first_harmonic(time, ds["motion_heave"][:], omega, args.periods) / amplitude
    pitch = first_harmonic(time, ds["motion_pitch"][:], omega, args.periods) / (k * amplitude)
    vbm = first_harmonic(time, ds["vertical_bending_moment"][:, 0], omega, args.periods) / amplitude
    measured_vbm = number(row["vbm4_first_harmonic_Nm"]) / (0.5 * number(row["wave_height_m"]))
    print(f"ISSC 2021 6750 TEU, run {args.run} (H/lambda {row['steepness_H_over_lambda']}), hydroflex A = {amplitude:.4g} m")
    for name, ours, theirs in (("heave/A", heave, number(row["heave_over_A"])),
                               ("pitch/kA", pitch, number(row["pitch_over_kA"])),
                               ("VBM_4/A [N m/m]", vbm, measured_vbm)):
        print(f"  {name:16s} hydroflex {ours:10.4g}   tank {theirs:10.4g}   {100.0 * (ours / theirs - 1.0):+6.1f} %")
    # The run's VBM is wave-induced (the still water subtracted): hogging peak = max, sagging = −min.
    high, low = harmonic_peaks(time, ds["vertical_bending_moment"][:, 0], omega, args.periods)
    hog, sag = high, -low
    tank_hog, tank_sag = number(row["hog_peak_Nm"]), number(row["sag_peak_Nm"])
    for name, ours, theirs in (("hog peak [N m]", hog, tank_hog), ("sag peak [N m]", sag, tank_sag),
                               ("sag/hog", sag / hog, tank_sag / tank_hog)):
        print(f"  {name:16s} hydroflex {ours:10.4g}   tank {theirs:10.4g}   {100.0 * (ours / theirs - 1.0):+6.1f} %")


if __name__ == "__main__":
    main()

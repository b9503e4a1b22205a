#!/usr/bin/python3
"""The numbers of docs/validation.md "Table 1 on the DTC" from the results.nc of the coupled runs
of validation/dtc_table1/case_*.yaml (split_whipping, sensors), one markdown row per run.

  /usr/bin/python3 validation/scripts/dtc_table1_summary.py out/dtc_table1/17/results.nc [...] [--cut 177.5]

Over the steady window (after the ramp of `waves.ramp_periods` encounter periods), at the cut
nearest --cut (default midship, 177.5 m from the AP):
  wave VBM     first harmonic at the encounter period of the VBM without slamming;
  springing    the VBM without slamming band-passed to 0.75 ... 1.25 x the wet 2-node frequency
               estimate (FFT of the window): its largest |value|;
  whipping     the largest |whipping_vertical_bending_moment| (total minus without slamming);
  hog / sag    the largest and smallest total VBM, and those without slamming;
  whip share   whipping peak / largest |total VBM|;
  per slam     the 2-node ring amplitude each slam adds to the whipping VBM, whatever the earlier
               rings left (complex demodulation at the wet 2-node frequency, the rings' frequency and
               damping fitted from the free decays between the steady slams; hydroflex_post.whipping,
               docs/theory/statistics.md §8):
               mean and sample standard deviation over the slams after the ramp (slams: the 2-node
               modal slamming force above 5 % of its largest value), with the number of slams;
  modal 2-node the largest 2-node modal slamming force;
  sensors      sensor_peak_mean3 (whole run): the largest of the force panels, the largest of
               their impact parts (sensor_peak_mean3_impact) and the largest gauge pressure.
No reference values: the structural model is an ASSUMPTION (validation/dtc_table1/SOURCE.md)."""
import argparse
import math
import os
import sys

import numpy as np
import yaml

from compare_common import GRAVITY, harmonic_fit, open_results

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from hydroflex_post import whipping  # noqa: E402


def encounter_period(case):
    waves = case["waves"]
    omega = 2.0 * math.pi / float(waves["period"])
    speed = float(case.get("speed", 0.0) or 0.0)
    omega_e = omega - omega ** 2 / GRAVITY * speed * math.cos(math.radians(float(waves["heading_deg"])))
    return 2.0 * math.pi / abs(omega_e)


def band_peak(t, y, f_low, f_high):
    """Largest |y| of y band-passed to [f_low, f_high] Hz (brick-wall FFT, uniform t)."""
    spectrum = np.fft.rfft(y - y.mean())
    f = np.fft.rfftfreq(len(y), t[1] - t[0])
    spectrum[(f < f_low) | (f > f_high)] = 0.0
    return float(np.abs(np.fft.irfft(spectrum, len(y))).max())


def summary(path, cut):
    ds = open_results(path)
    case = yaml.safe_load(ds.getncattr("case_text"))
    te = encounter_period(case)
    t = np.asarray(ds["time"][:], dtype=float)
    window = t >= float(case["waves"].get("ramp_periods", 3)) * te
    k = int(np.argmin(np.abs(np.asarray(ds["cut_x"][:]) - cut)))
    total = np.asarray(ds["vertical_bending_moment"][:, k])[window]
    calm = np.asarray(ds["vertical_bending_moment_without_slamming"][:, k])[window]
    whip = np.asarray(ds["whipping_vertical_bending_moment"][:, k])[window]
    tw = t[window]
    modes = [str(m) for m in ds["mode"][:]]
    two = modes.index("vertical_bending_2node")
    f2 = float(ds["wet_frequency_estimate"][two])
    _, wave_amplitude, *_ = harmonic_fit(tw, calm, te, 1)
    modal = np.asarray(ds["modal_slamming_force"][:, two])
    slams = whipping.slam_intervals(t, modal, merge_gap=whipping.filter_support(f2))
    steady_start = float(t[window][0])
    per_slam = whipping.whipping_per_slam(t, np.asarray(ds["whipping_vertical_bending_moment"][:, k]), f2, slams,
                                          fit_after=steady_start)
    steady_slams = per_slam.summary(after=steady_start)
    kinds = [str(s) for s in ds["sensor_kind"][:]]
    mean3 = np.asarray(ds["sensor_peak_mean3"][:])
    mean3_impact = np.asarray(ds["sensor_peak_mean3_impact"][:])
    forces = [i for i, s in enumerate(kinds) if s == "force"]
    gauges = [i for i, s in enumerate(kinds) if s == "pressure"]
    top = max(forces, key=lambda i: mean3[i]) if forces else None
    top_impact = max(forces, key=lambda i: mean3_impact[i]) if forces else None
    return {
        "name": os.path.basename(os.path.dirname(os.path.abspath(path))),
        "te": te, "periods": (tw[-1] - tw[0]) / te, "cut": float(ds["cut_x"][k]),
        "wave": wave_amplitude, "spring": band_peak(tw, calm, 0.75 * f2, 1.25 * f2),
        "whip": float(np.abs(whip).max()), "hog": float(total.max()), "sag": float(total.min()),
        "hog0": float(calm.max()), "sag0": float(calm.min()),
        "share": float(np.abs(whip).max() / np.abs(total).max()),
        "modal": float(modal[window].max()),
        "per_slam": steady_slams, "ring_damping": per_slam.damping_ratio, "ring_frequency": per_slam.ring_frequency,
        "sensor": str(ds["sensor"][top]) if top is not None else "-",
        "force": float(mean3[top]) if top is not None else float("nan"),
        "impact_sensor": str(ds["sensor"][top_impact]) if top_impact is not None else "-",
        "impact": float(mean3_impact[top_impact]) if top_impact is not None else float("nan"),
        "pressure": float(mean3[gauges].max()) if gauges else float("nan"),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", nargs="+")
    parser.add_argument("--cut", type=float, default=177.5, help="x of the cut, m from the AP")
    args = parser.parse_args()
    print("| run | Te (s), periods | wave VBM ampl. | springing peak | whipping peak | total hog / sag "
          "| without slamming hog / sag | whip share | whipping per slam, mean of the steady slams ± sd (n; ring f, ζ) "
          "| 2-node modal slam peak | force mean3: total; impact | gauge mean3 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for path in args.results:
        s = summary(path, args.cut)
        print(f"| {s['name']} (cut {s['cut']:g} m) | {s['te']:.2f}, {s['periods']:.1f} | {s['wave'] / 1e9:.2f} GN m "
              f"| {s['spring'] / 1e9:.3f} GN m | {s['whip'] / 1e9:.2f} GN m | {s['hog'] / 1e9:.2f} / {s['sag'] / 1e9:.2f} GN m "
              f"| {s['hog0'] / 1e9:.2f} / {s['sag0'] / 1e9:.2f} GN m | {100 * s['share']:.0f} % "
              f"| {s['per_slam']['mean'] / 1e9:.2f} ± {s['per_slam']['std'] / 1e9:.2f} GN m ({s['per_slam']['count']}; "
              f"{s['ring_frequency']:.4f} Hz, {s['ring_damping']:.4f}) | {s['modal']:.3g} "
              f"| {s['sensor']} {s['force'] / 1e3:.0f} kN; {s['impact_sensor']} {s['impact'] / 1e3:.0f} kN | {s['pressure'] / 1e3:.0f} kPa |")


if __name__ == "__main__":
    main()

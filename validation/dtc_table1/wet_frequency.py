"""Wet 2-node frequency of a calm-water ring (ring_2node.yaml): the period of the 2-node modal
coordinate in results.nc by its zero up-crossings (SOURCE.md).
    /usr/bin/python3 validation/dtc_table1/wet_frequency.py out/dtc_table1/ring_2node/results.nc
"""
import sys

import netCDF4
import numpy as np

ds = netCDF4.Dataset(sys.argv[1])
t = np.asarray(ds["time"][:], dtype=float)
modes = [str(m) for m in ds["mode"][:]]
q = np.asarray(ds["modal_coordinate"][:, modes.index("vertical_bending_2node")], dtype=float)
y = q - q[len(t) // 2:].mean()             # about the mean of the second half
up = np.where((y[:-1] < 0) & (y[1:] >= 0))[0]
crossings = t[up] - y[up] * (t[up + 1] - t[up]) / (y[up + 1] - y[up])
periods = np.diff(crossings)
print("dry frequencies (Hz)", np.round(ds["dry_frequency"][:], 4))
print("wet estimate eig(K + C, M + a0) (Hz)", np.round(ds["wet_frequency_estimate"][:], 4))
print("zero up-crossing periods (s)", np.round(periods, 4))
print(f"wet 2-node frequency {1 / periods.mean():.4f} Hz (mean of {len(periods)} periods, "
      f"spread {100 * (periods.max() - periods.min()) / 2 / periods.mean():.2f} %)")

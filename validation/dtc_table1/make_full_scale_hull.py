"""Writes the DTC hull at full scale (the openfoam-examples STL times 59.407) as a binary STL.

The hull block's `scale:` cannot be used by `case: hydroelastic` yet: the beam placement check
reads the scale as a rotation ("the beam needs a hull placed by a translation ... found a rotation
of 58.4 rad"; SOURCE.md). The case files of this folder and examples/hydroelastic_dtc_*.yaml read
this file instead. Output (git-ignored): out/dtc_full_scale/DTC-full-scale.stl from the repository
root. Run (Makefile targets `demo` and `table1` do):
    /usr/bin/python3 validation/dtc_table1/make_full_scale_hull.py
"""
import os
import sys
import numpy as np
import dtc_geometry as geo

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
out = os.path.join(root, "out", "dtc_full_scale", "DTC-full-scale.stl")
if os.path.exists(out) and os.path.getmtime(out) > os.path.getmtime(geo.STL):
    sys.exit(0)
tri = geo.read_triangles()
normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
normal /= np.maximum(np.linalg.norm(normal, axis=1), 1e-300)[:, None]
record = np.zeros(len(tri), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
record["n"] = normal
record["v"] = tri
os.makedirs(os.path.dirname(out), exist_ok=True)
with open(out + ".tmp", "wb") as f:
    f.write(b"DTC hull, full scale (openfoam-examples DTC-scaled.stl x 59.407)".ljust(80, b" "))
    f.write(np.uint32(len(tri)).tobytes())
    f.write(record.tobytes())
os.replace(out + ".tmp", out)
print("wrote", out, len(tri), "triangles")

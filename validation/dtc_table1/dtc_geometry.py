"""Cuts of the DTC hull (Debian's openfoam-examples STL, model 1:59.407) at full scale.

Shared by make_mass_model.py and sensor_positions.py: the STL read once, scaled to full scale,
half-breadth y(x, z) (the largest |y| of the hull cut at x and height z) and the immersed
sectional area A(x) = 2 int_0^T y(x, z) dz. Frame: the STL's, times SCALE (x from the AP, positive
forward; z above the keel). Run as a script it prints the check against the hydrostatics run.
"""
import gzip
import numpy as np

STL = "/usr/share/doc/openfoam-examples/examples/resources/geometry/DTC-scaled.stl.gz"
SCALE = 59.407   # model scale 1:59.407 (references.md section 7)
DRAFT = 14.5     # m, design draught (references.md section 7)


def read_triangles(path=STL, scale=SCALE):
    """(n, 3, 3) vertex array of the ASCII STL, in m at full scale."""
    with gzip.open(path, "rt") as f:
        verts = [line.split()[1:4] for line in f if line.lstrip().startswith("vertex")]
    return np.asarray(verts, dtype=float).reshape(-1, 3, 3) * scale


def cut_segments(tri, x):
    """Segments (m, 2, 2) in (y, z) of the hull's cut by the plane at x."""
    d = tri[:, :, 0] - x
    crossing = (d.min(axis=1) < 0) & (d.max(axis=1) > 0)
    t = tri[crossing]
    d = d[crossing]
    pts = []
    for a, b in ((0, 1), (1, 2), (2, 0)):
        s = (d[:, a] * d[:, b]) < 0
        w = d[:, a] / np.where(s, d[:, a] - d[:, b], 1.0)
        p = t[:, a, 1:] + w[:, None] * (t[:, b, 1:] - t[:, a, 1:])
        pts.append(np.where(s[:, None], p, np.nan))
    pts = np.stack(pts, axis=1)                 # (m, 3, 2): two valid points per triangle
    ok = ~np.isnan(pts[:, :, 0])
    keep = ok.sum(axis=1) == 2
    seg = np.array([p[o] for p, o in zip(pts[keep], ok[keep])])
    return seg.reshape(-1, 2, 2)


def half_breadth(seg, z):
    """Largest |y| of the cut at height z (0 where the cut does not reach z)."""
    z0, z1 = seg[:, 0, 1], seg[:, 1, 1]
    s = (np.minimum(z0, z1) <= z) & (np.maximum(z0, z1) > z) & (z1 != z0)
    if not s.any():
        return 0.0
    w = (z - z0[s]) / (z1[s] - z0[s])
    y = seg[s, 0, 0] + w * (seg[s, 1, 0] - seg[s, 0, 0])
    return float(np.abs(y).max())


def section_area(seg, draft=DRAFT, nz=120):
    """Immersed area 2 int_0^T y dz of one cut (trapezoidal rule over nz strips)."""
    z = np.linspace(0.0, draft, nz + 1)
    y = np.array([half_breadth(seg, zi) for zi in z])
    return float(2.0 * np.trapz(y, z))


def x_extent(tri):
    return float(tri[:, :, 0].min()), float(tri[:, :, 0].max())


if __name__ == "__main__":
    tri = read_triangles()
    xa, xf = x_extent(tri)
    xs = np.linspace(xa, xf, 401)[1:-1]
    areas = np.array([section_area(cut_segments(tri, x)) for x in xs])
    vol = np.trapz(areas, xs)
    print(f"x from {xa:.3f} to {xf:.3f} m; volume {vol:.0f} m3; LCB {np.trapz(areas * xs, xs) / vol:.3f} m")

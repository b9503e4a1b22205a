"""Writes dtc_segment_masses.csv: the ASSUMED mass model of the DTC at full scale (SOURCE.md).

Twenty equal segments over the hull's length (the STL's x extent), each a point mass at the
segment's mid-length, height KG. The masses are a blend of three shapes, solved so that
  total mass   = rho * displaced volume (the hydrostatics run) minus the light backbone,
  LCG          = LCB (the backbone included),
  pitch radius of gyration about G = 0.25 Lpp (segment own inertias included):
    m_i = a * B_i + b * U_i + c * E_i
with B_i the buoyancy of the segment at the design draught (the hull cut here), U_i uniform and
E_i = U_i ((x_i - x_mid) / (L / 2))**2 weighted toward the ends. Run:
    /usr/bin/python3 validation/dtc_table1/make_mass_model.py
"""
import os
import numpy as np
import dtc_geometry as geo

RHO = 1025.0
VOLUME = 173398.051261        # m3, hydroflex hydrostatics at T = 14.5 m (SOURCE.md)
LCB = 2.92989866153 * geo.SCALE  # m from the AP (the run reports the file's units)
LPP = 355.0
K_YY = 0.25 * LPP             # pitch radius of gyration about G (issue 13)
KG = 19.85                    # m above the keel (SOURCE.md)
BREADTH = 51.0
SEGMENTS = 20
BACKBONE_MASS_PER_LENGTH = 500.0  # kg/m, the beam's own sections (case files)
X_AFT, X_FORE = -6.7, 366.0       # beam ends (inside the STL's -6.743 ... 366.071 m)

here = os.path.dirname(os.path.abspath(__file__))
tri = geo.read_triangles()
edges = np.linspace(X_AFT, X_FORE, SEGMENTS + 1)
length = edges[1] - edges[0]
x_mid = 0.5 * (edges[:-1] + edges[1:])

# Buoyancy per segment: sectional areas on a fine grid integrated over each segment.
buoy = np.empty(SEGMENTS)
for i in range(SEGMENTS):
    xs = np.linspace(edges[i], edges[i + 1], 9)
    areas = [geo.section_area(geo.cut_segments(tri, x)) for x in xs]
    buoy[i] = RHO * np.trapz(areas, xs)
x_buoy = x_mid  # point masses at mid-segment

uniform = np.full(SEGMENTS, 1.0)
centre = 0.5 * (X_AFT + X_FORE)
ends = ((x_mid - centre) / (0.5 * (X_FORE - X_AFT))) ** 2
own_iyy = length ** 2 / 12.0      # per unit mass: a segment's own pitch inertia (uniform bar)

total = RHO * VOLUME
backbone = BACKBONE_MASS_PER_LENGTH * (X_FORE - X_AFT)
backbone_x = centre
backbone_i = backbone * ((backbone_x - LCB) ** 2 + (X_FORE - X_AFT) ** 2 / 12.0)

shapes = np.stack([buoy / buoy.sum(), uniform / uniform.sum(), ends / ends.sum()], axis=1)
rows = np.array([
    shapes.sum(axis=0),                                          # mass
    (shapes * (x_mid - LCB)[:, None]).sum(axis=0),               # first moment about LCB
    (shapes * ((x_mid - LCB) ** 2 + own_iyy)[:, None]).sum(axis=0),   # pitch inertia about LCB
])
rhs = np.array([total - backbone, -backbone * (backbone_x - LCB), total * K_YY ** 2 - backbone_i])
coef = np.linalg.solve(rows, rhs)
mass = shapes @ coef
if (mass <= 0).any():
    raise SystemExit(f"a segment mass is not positive: {mass}")

x_g = (np.sum(mass * x_mid) + backbone * backbone_x) / (mass.sum() + backbone)
i_yy = np.sum(mass * ((x_mid - x_g) ** 2 + own_iyy)) + backbone * ((backbone_x - x_g) ** 2 + (X_FORE - X_AFT) ** 2 / 12)
m_all = mass.sum() + backbone
print(f"blend: buoyancy {coef[0]:.4e} kg, uniform {coef[1]:.4e} kg, ends {coef[2]:.4e} kg")
print(f"total {m_all:.6e} kg (rho V {total:.6e}, {100 * (m_all / total - 1):+.4f} %)")
print(f"LCG {x_g:.3f} m (LCB {LCB:.3f}, {100 * (x_g - LCB) / LPP:+.4f} % of Lpp)")
print(f"k_yy {np.sqrt(i_yy / m_all):.3f} m = {np.sqrt(i_yy / m_all) / LPP:.4f} Lpp")
print(f"buoyancy curve alone: k_yy {np.sqrt(np.sum(buoy * ((x_mid - LCB) ** 2 + own_iyy)) / buoy.sum()) / LPP:.4f} Lpp")

out = os.path.join(here, "dtc_segment_masses.csv")
with open(out, "w") as f:
    f.write("# DTC full scale, ASSUMED mass model (validation/dtc_table1/SOURCE.md), written by "
            "make_mass_model.py: kg, m, kg m2; x from the AP, z above the keel; 'x_connection' is the "
            "fore end of the segment.\n")
    f.write("segment,mass_kg,x_cog_m,y_cog_m,z_cog_m,Ixx,Iyy,Izz,Ixz,x_connection_m\n")
    for i in range(SEGMENTS):
        m = mass[i]
        ixx = m * (0.40 * BREADTH) ** 2          # roll radius 0.40 B (assumed; not used by heave/pitch)
        iyy = m * own_iyy
        izz = m * (own_iyy + BREADTH ** 2 / 12.0)
        joint = f",{edges[i + 1]:.4f}" if i + 1 < SEGMENTS else ""   # the last segment ends at the bow
        f.write(f"S{i + 1},{m:.6e},{x_mid[i]:.4f},0.0,{KG:.3f},{ixx:.6e},{iyy:.6e},{izz:.6e},0.0{joint}\n")
print("wrote", out)

# The same ship at model scale 1:59.407 by Froude scaling (lengths / s, masses / s^3, inertias / s^5;
# the density is kept at 1025 kg/m3 so that the model case is the full-scale case scaled exactly).
s = geo.SCALE
out = os.path.join(here, "dtc_segment_masses_model_scale.csv")
with open(out, "w") as f:
    f.write("# DTC model scale 1:59.407 (Froude, sea-water density kept), the ASSUMED mass model of "
            "dtc_segment_masses.csv scaled by make_mass_model.py: kg, m, kg m2; x from the AP, z above the keel.\n")
    f.write("segment,mass_kg,x_cog_m,y_cog_m,z_cog_m,Ixx,Iyy,Izz,Ixz,x_connection_m\n")
    for i in range(SEGMENTS):
        m = mass[i]
        inertia = [m * (0.40 * BREADTH) ** 2, m * own_iyy, m * (own_iyy + BREADTH ** 2 / 12.0)]
        joint = f",{edges[i + 1] / s:.6f}" if i + 1 < SEGMENTS else ""
        f.write(f"S{i + 1},{m / s ** 3:.6e},{x_mid[i] / s:.6f},0.0,{KG / s:.6f},"
                + ",".join(f"{v / s ** 5:.6e}" for v in inertia) + f",0.0{joint}\n")
print("wrote", out)

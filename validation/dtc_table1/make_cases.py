"""Writes the case files of validation/dtc_table1/ and examples/hydroelastic_dtc_case17_demo.yaml.

One place for what the seven coupled DTC cases share (hull, beam, mesh, slamming and sensor layout;
SOURCE.md) and for what differs (the seed's Table 1: T, H, heading, speed; method.md section 10).
Sensor y is the hull's half-breadth at the sensor's (x, z), cut from the STL (dtc_geometry.py).
Run after changing anything here:
    /usr/bin/python3 validation/dtc_table1/make_cases.py
"""
import math
import os
import re
import yaml

import dtc_geometry as geo

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
KNOT = 1852.0 / 3600.0
G = 9.81

# The seed's Table 1 (method.md section 10): T (s), H (m), heading (deg), speed (kn), slamming.
TABLE1 = {
    "14-2D": (14.341, 12.0, 180, 18.0, "bow"),
    "17": (15.4, 9.0, 180, 18.0, "bow"),
    "18": (15.4, 12.0, 180, 18.0, "bow"),
    "411": (15.4, 12.0, 180, 10.0, "both"),
    "52": (13.65, 9.0, 0, 0.0, "stern"),
    "58": (14.341, 12.0, 0, 0.0, "stern"),
}
BOW_RANGE = [295.0, 355.0]     # m from the AP: the bow flare up to the FP (the stem above the bulb)
STERN_RANGE = [-6.0, 14.0]     # m: the counter (its flat bottom near the waterline), forward of it the skeg
RAMP_PERIODS = 3
STEADY_PERIODS = 6             # >= 5 encounter periods after the ramp (issue 13)
TIME_STEP = 0.019              # s: 20 steps per period of the 4-node mode (2.54 Hz dry: 0.0197 s)
# The free-surface low-pass filter every 0.38 s (20 steps of 0.019 s) as a time, so that a time-step
# refinement keeps its dissipation per second (docs/validation.md, "Table 1 on the DTC").
FILTER_PERIOD = 20 * TIME_STEP
# The six Table 1 cases step at twice TIME_STEP: on their mesh the whipping, the wave VBM and the
# slamming loads at 0.038 s are those at 0.019 s within the slam-to-slam scatter (docs/validation.md,
# "Table 1 on the DTC", the time-step check of case 17), and 80 s of case 17 then run within the
# 2-minute target (docs/performance.md). The 2-node ring has 60 steps per wet period.
TABLE1_TIME_STEP = 2 * TIME_STEP
SENSOR_SIZE = [2.6, 2.6]       # m: force panels (the 6750 TEU example's 0.04 m at 1:65)
# The flow mesh and basis flow of the six Table 1 cases: Neumann-Kelvin at 40 free-surface panels per
# L, the configuration that converges in the wave VBM and the slamming loads (docs/validation.md,
# "Why the 60-per-L run fell, and what converges"). The double body stagnates behind the DTC's
# transom and cannot be refined past 40 per L there without a transom condition.
TABLE1_MESH = {"basis_flow": "uniform", "stations": 60, "girth": 14, "panels_per_length": 40, "num_side": 32,
               "time_step": TABLE1_TIME_STEP}
# The ring (the wet-frequency tuning of SOURCE.md) and the 5-minute demo keep the coarse mesh they
# were made with: double body, body 40 x 10, 20 free-surface panels per L.
COARSE_MESH = {"basis_flow": None, "stations": 40, "girth": 10, "panels_per_length": 20, "num_side": 16,
               "time_step": TIME_STEP}
NK_COMMENT = ("# basis_flow: uniform (Neumann-Kelvin): the double-body basis flow stagnates behind the transom, where\n"
              "# a refined free surface carries a growing mode (docs/validation.md, \"Table 1 on the DTC\").\n")


def sensors(tri, xs, zs_of_x, gauges):
    """14 force panels (7 x times 2 z) and 4 pressure gauges, y from the hull cut."""
    out = []
    n = 0
    for k in range(2):
        for x in xs:
            seg = geo.cut_segments(tri, x)
            z = zs_of_x(seg, k)
            n += 1
            out.append(f"  - {{name: F{n}, position: [{x:g}, {geo.half_breadth(seg, z):.3f}, {z:.3f}], "
                       f"size: [{SENSOR_SIZE[0]:g}, {SENSOR_SIZE[1]:g}]}}")
    for i, (x, k) in enumerate(gauges):
        seg = geo.cut_segments(tri, x)
        z = zs_of_x(seg, k)
        out.append(f"  - {{name: P{i + 1}, position: [{x:g}, {geo.half_breadth(seg, z):.3f}, {z:.3f}]}}")
    return out


def bow_z(seg, k):
    return [18.0, 22.0, 16.0, 20.0][k]           # m above the keel (waterline 14.5 m)


def stern_z(seg, k):
    keel = float(seg[:, :, 1].min())
    return keel + [0.6, 1.6, 0.3, 1.1][k]         # just above the counter's bottom


def layout(tri):
    bow = sensors(tri, [324, 328, 332, 336, 340, 344, 348], bow_z, [(336, 2), (336, 3), (344, 2), (344, 3)])
    stern = sensors(tri, [-4, -2, 0, 2, 4, 6, 8], stern_z, [(0, 2), (0, 3), (4, 2), (4, 3)])
    return bow, stern


def encounter_period(period, heading_deg, speed):
    omega = 2 * math.pi / period
    k = omega ** 2 / G
    omega_e = omega - k * speed * math.cos(math.radians(heading_deg))
    return 2 * math.pi / abs(omega_e)


def case_text(name, period, height, heading, knots, region, sensor_rows, hull, masses, steady, header,
              cache="../../out/dtc_table1/cache", mesh=TABLE1_MESH):
    speed = knots * KNOT
    te = encounter_period(period, heading, speed)
    duration = round((RAMP_PERIODS + steady) * te + 0.5)
    if region == "bow":
        slam = f"slamming: {{model: gwm, sections: 41, x_range: [{BOW_RANGE[0]:g}, {BOW_RANGE[1]:g}], contact_points: 60}}"
    elif region == "stern":
        slam = f"slamming: {{model: gwm, sections: 41, x_range: [{STERN_RANGE[0]:g}, {STERN_RANGE[1]:g}], contact_points: 60}}"
    else:
        slam = (f"slamming:\n  model: gwm\n  contact_points: 60\n  regions:\n"
                f"    - {{x_range: [{STERN_RANGE[0]:g}, {STERN_RANGE[1]:g}], sections: 20}}\n"
                f"    - {{x_range: [{BOW_RANGE[0]:g}, {BOW_RANGE[1]:g}], sections: 41}}")
    speed_line = f"speed: {speed:.3f}   # {knots:g} kn\n" if knots > 0 else ""
    basis_line = ""
    if mesh["basis_flow"]:
        at_rest = "# At zero speed the two basis flows coincide; the key keeps the six cases alike.\n"
        basis_line = f"{NK_COMMENT}{'' if knots > 0 else at_rest}basis_flow: {mesh['basis_flow']}\n"
    return f"""{header}
case: hydroelastic
hull: {{file: {hull}, format: stl}}
condition: {{draft: 14.5, trim_deg: 0.0, lcg: 174.056, vcg: 19.85}}   # design draught; KG assumed (SOURCE.md)
water: {{density: 1025.0}}
{speed_line}{basis_line}# Set-up data of this mesh (the flow's LU and Dirichlet-to-Neumann matrix, the slamming tables),
# reused by every case of the same mesh and speed:
cache_directory: {cache}
dofs: [heave, pitch]
panels: {{stations: {mesh['stations']}, girth: {mesh['girth']}}}
free_surface: {{upstream_lengths: 1.5, downstream_lengths: 1.5, side_lengths: 1.5, damping_lengths: 1.0,
               panels_per_length: {mesh['panels_per_length']}, num_side: {mesh['num_side']}, filter_period: {FILTER_PERIOD:g}}}
time: {{time_step: {mesh['time_step']:g}, duration: {duration:g}}}   # ramp {RAMP_PERIODS} + {steady} encounter periods of {te:.3f} s
structure:
  model: modes
  beam:
    x_aft: -6.7
    length: 372.7
    elements: 40
    ends: free
    sections:   # light uniform backbone (SOURCE.md); EI and kGA scaled together by the target
      - {{x: -6.7, mass_per_length: 500.0, bending_stiffness_vertical: 7.0e13, shear_stiffness_vertical: 2.0e11,
         neutral_axis_z: 13.6, mass_centre_z: 19.85}}
    point_masses_file: {masses}
    target_two_node_frequency: 0.587   # Hz dry: 0.43 Hz wet (ring_2node.yaml, SOURCE.md)
  beam_offset: {{x: 0.0, z: 0.0}}   # the hull file's frame: x from the AP, z above the keel
  elastic_modes: 3
  damping_ratio: 0.02
waves: {{height: {height:g}, period: {period:g}, heading_deg: {heading}, ramp_periods: {RAMP_PERIODS}}}
sectional_loads: {{cuts_x: [88.75, 177.5, 266.25]}}   # 0.25, 0.5, 0.75 Lpp
{slam}
split_whipping: true
sensors:
""" + "\n".join(sensor_rows) + "\n"


def model_scale(text, header):
    """The full-scale case text at model scale 1:59.407 by Froude scaling (SOURCE.md), the hull
    file of openfoam-examples itself; the sea-water density is kept (an exact scaling)."""
    s = geo.SCALE
    r = math.sqrt(s)
    case = yaml.safe_load(text)
    case["hull"] = {"file": geo.STL, "format": "stl"}
    for key in ("draft", "lcg", "vcg"):
        case["condition"][key] = round(case["condition"][key] / s, 7)
    case["speed"] = round(case["speed"] / r, 6)
    case["free_surface"]["filter_period"] = round(case["free_surface"]["filter_period"] / r, 7)
    case["time"] = {"time_step": round(case["time"]["time_step"] / r, 7),
                    "duration": round(case["time"]["duration"] / r, 4)}
    beam = case["structure"]["beam"]
    beam["x_aft"] = round(beam["x_aft"] / s, 6)
    beam["length"] = round(beam["length"] / s, 6)
    for row in beam["sections"]:
        row.update({"x": round(row["x"] / s, 6), "mass_per_length": round(row["mass_per_length"] / s ** 2, 6),
                    "bending_stiffness_vertical": float(f"{float(row['bending_stiffness_vertical']) / s ** 5:.6e}"),
                    "shear_stiffness_vertical": float(f"{float(row['shear_stiffness_vertical']) / s ** 3:.6e}"),
                    "neutral_axis_z": round(row["neutral_axis_z"] / s, 6),
                    "mass_centre_z": round(row["mass_centre_z"] / s, 6)})
    beam["point_masses_file"] = "dtc_segment_masses_model_scale.csv"
    beam["target_two_node_frequency"] = round(beam["target_two_node_frequency"] * r, 5)
    case["waves"]["height"] = round(case["waves"]["height"] / s, 6)
    case["waves"]["period"] = round(case["waves"]["period"] / r, 6)
    case["sectional_loads"]["cuts_x"] = [round(x / s, 6) for x in case["sectional_loads"]["cuts_x"]]
    case["slamming"]["x_range"] = [round(x / s, 6) for x in case["slamming"]["x_range"]]
    for sensor in case["sensors"]:
        sensor["position"] = [round(v / s, 6) for v in sensor["position"]]
        if "size" in sensor:
            sensor["size"] = [round(v / s, 6) for v in sensor["size"]]
    return header + "\n" + yaml.safe_dump(case, sort_keys=False, default_flow_style=None, width=110)


def main():
    tri = geo.read_triangles()
    bow, stern = layout(tri)
    hull = "../../out/dtc_full_scale/DTC-full-scale.stl"
    for name, (period, height, heading, knots, region) in TABLE1.items():
        header = (f"# The seed's Table 1 case {name} on the DTC at full scale (validation/dtc_table1/SOURCE.md):\n"
                  f"# T = {period:g} s, H = {height:g} m, heading {heading} deg, {knots:g} kn; {region} slamming.\n"
                  "# Written by make_cases.py (edit there). The full-scale hull is made by make_full_scale_hull.py:\n"
                  "#   /usr/bin/python3 validation/dtc_table1/make_full_scale_hull.py\n"
                  f"#   hydroflex run validation/dtc_table1/case_{name}.yaml -o out/dtc_table1/{name}")
        rows = stern if region == "stern" else bow
        text = case_text(name, period, height, heading, knots, region, rows, hull,
                         "dtc_segment_masses.csv", STEADY_PERIODS, header)
        with open(os.path.join(HERE, f"case_{name}.yaml"), "w") as f:
            f.write(text)
    header = ("# The seed's Table 1 case 17 on the DTC at MODEL scale 1:59.407 (Froude scaling of case_17.yaml,\n"
              "# sea-water density kept; SOURCE.md): the same run as a tank test would make it, on the unscaled\n"
              "# STL of openfoam-examples. Written by make_cases.py (edit there).\n" + NK_COMMENT +
              "#   hydroflex run validation/dtc_table1/case_17_model_scale.yaml -o out/dtc_table1/17_model_scale")
    with open(os.path.join(HERE, "case_17_model_scale.yaml"), "w") as f:
        f.write(model_scale(case_text("17", *TABLE1["17"], bow, hull, "dtc_segment_masses.csv",
                                      STEADY_PERIODS, ""), header))
    header = ("# The main demo (`make demo`): the seed's Table 1 case 17 on the DTC at full scale, shortened to\n"
              "# a 3-period ramp and 3 encounter periods: T = 15.4 s, H = 9 m, head seas, 18 kn, bow-flare\n"
              "# slamming (GWM, 41 sections), split_whipping, 14 force panels and 4 pressure gauges near the FP.\n"
              "# Mass and stiffness are ASSUMED (validation/dtc_table1/SOURCE.md); the full case is\n"
              "# validation/dtc_table1/case_17.yaml. Written by validation/dtc_table1/make_cases.py.\n"
              "#   /usr/bin/python3 validation/dtc_table1/make_full_scale_hull.py\n"
              "#   hydroflex run examples/hydroelastic_dtc_case17_demo.yaml -o out/demo && hydroflex plot out/demo/results.nc")
    text = case_text("17", *TABLE1["17"], bow, "../out/dtc_full_scale/DTC-full-scale.stl",
                     "../validation/dtc_table1/dtc_segment_masses.csv", 3, header, cache="../out/cache",
                     mesh=COARSE_MESH)
    with open(os.path.join(ROOT, "examples", "hydroelastic_dtc_case17_demo.yaml"), "w") as f:
        f.write(text)
    ring = ("# Calm-water ring of the DTC at zero speed: the 2-node mode released from q = 100 kg^0.5 m; the\n"
            "# period of its modal coordinate gives the wet 2-node frequency (SOURCE.md, wet_frequency.py).\n"
            "# Written by make_cases.py.\n"
            "#   hydroflex run validation/dtc_table1/ring_2node.yaml -o out/dtc_table1/ring_2node\n")
    body = case_text("ring", 15.4, 1.0, 180, 0.0, "bow", bow, hull, "dtc_segment_masses.csv", 3, ring,
                     mesh=COARSE_MESH)
    body = body.split("waves:")[0]   # calm water: no waves, slamming or sensors
    body = re.sub(r"time: \{[^}]*\}.*\n", f"time: {{time_step: {TIME_STEP:g}, duration: 30}}\n", body)
    body += "initial: {mode: vertical_bending_2node, value: 100.0}\nsectional_loads: {cuts_x: [177.5]}\n"
    with open(os.path.join(HERE, "ring_2node.yaml"), "w") as f:
        f.write(body)


if __name__ == "__main__":
    main()

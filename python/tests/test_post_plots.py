"""Tests of the naval-architecture plots: names by DOF, one unit per axis, bar charts, mode shapes,
non-dimensional coefficients and the reference overlay. They read the figures' labels and curves,
not pixels, from small synthetic results files shaped like the writers' (cases/*_case.cpp)."""

import os
import re
import sys

import netCDF4
import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import hydroflex_post  # noqa: E402
from hydroflex_post import dofs as D  # noqa: E402
from hydroflex_post import plot as hplot  # noqa: E402
from hydroflex_post.reference import ReferenceError, read_reference  # noqa: E402

DOFS = ["surge", "heave", "pitch"]


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")
OMEGA = np.array([2.0, 3.0, 4.0, 5.0, 6.0])
LENGTH = 6.0
GRAVITY = 9.81


def _labels(nc, dim, values):
    nc.createDimension(dim, len(values))
    v = nc.createVariable(dim, str, (dim,))
    for k, text in enumerate(values):
        v[k] = text


def _var(nc, name, dims, units, long_name, values):
    v = nc.createVariable(name, "f8", dims, fill_value=np.nan)
    v.units, v.long_name = units, long_name
    v[...] = values
    return v


def _write_radiation(path, attrs=None, reference=None):
    with netCDF4.Dataset(path, "w", format="NETCDF4") as nc:
        nc.createDimension("time", None)
        nc.createDimension("omega", len(OMEGA))
        _labels(nc, "dof_i", DOFS)
        _labels(nc, "dof_j", DOFS)
        _var(nc, "omega", ("omega",), "rad s-1", "radian frequency", OMEGA)
        _var(nc, "kL", ("omega",), "1", "deep-water wavenumber times waterline length", OMEGA**2 * LENGTH / GRAVITY)
        # magnitudes of a ship: kg ~ 1e3, kg m ~ 1e3, kg m2 ~ 1e4; surge-heave exactly zero
        base = np.array([[30.0, 0.0, 40.0], [0.0, 2000.0, 600.0], [40.0, 580.0, 5000.0]])
        a = np.array([base * (1 + 0.1 * k) for k in range(len(OMEGA))])
        _var(nc, "added_mass", ("omega", "dof_i", "dof_j"), "kg", "added mass A_ij(omega) (SI: kg, kg m, kg m2)", a)
        _var(nc, "radiation_damping", ("omega", "dof_i", "dof_j"), "kg s-1", "radiation damping B_ij(omega)", 2 * a)
        _var(nc, "added_mass_inf", ("dof_i", "dof_j"), "kg", "infinite-frequency added mass", base)
        t = nc.createVariable("time", "f8", ("time",))
        t.units, t.long_name = "s", "time"
        t[:] = np.linspace(0, 1, 6)
        _var(nc, "impulse_response", ("time", "dof_i", "dof_j"), "kg s-2", "retardation function K_ij(t)",
             np.array([base * np.cos(k) for k in range(6)]))
        nc.case_kind = "radiation"
        nc.status = "complete"
        nc.summary = "hydroflex radiation run\n  hull x: L = 6 m, displacement 826.7 kg; rotations about x = 2.9 m"
        for key, value in (attrs or {}).items():
            setattr(nc, key, value)
        if reference:
            nc.reference_file = str(reference)


def _figures(path, **kwargs):
    ds = hydroflex_post.open_results(str(path))
    reference = None
    if "reference_file" in ds.attrs:
        reference = read_reference(ds.attrs["reference_file"], length=LENGTH, gravity=GRAVITY)
    figures, messages = hplot.build_figures(ds, plt, reference=reference, **kwargs)
    return dict(figures), messages


def _data_axes(fig):
    return [ax for ax in fig.axes if ax.lines or ax.patches]


def _units_on(ax):
    units = {line.get_gid() for line in ax.lines}
    units |= {p.get_gid() for p in ax.patches if p.get_gid() is not None}
    return units


def _bracket_units(label):
    return re.findall(r"\[([^\]]*)\]", label)


def test_units_helpers():
    assert D.multiply_units("kg", "m", 2) == "kg m2"
    assert D.multiply_units("kg s-1", "m", 1) == "kg m s-1"
    assert D.multiply_units("N m-1", "m", 1) == "N m m-1"
    assert D.pretty_units("N m m-1") == "N·m/m"
    assert D.pretty_units("kg m2 s-1") == "kg·m²/s"
    assert D.pretty_units("1") == "–"
    assert D.pair_label("A", "heave", "pitch") == "A35 heave–pitch"
    assert D.pair_label("A", "pitch", "pitch") == "A55 pitch"


def test_radiation_panels_one_unit_each_and_every_term_named(tmp_path):
    path = tmp_path / "results.nc"
    _write_radiation(path)
    figs, _ = _figures(path)
    fig = figs["added_mass"]
    axes = _data_axes(fig)
    assert len(axes) == 3  # translational, coupled, rotational
    labels_by_axis = []
    for ax in axes:
        units = _units_on(ax)
        assert len(units) == 1, f"axis {ax.get_ylabel()} mixes {units}"
        assert _bracket_units(ax.get_ylabel()) == [D.pretty_units(units.pop())]
        labels_by_axis.append(ax.get_legend_handles_labels()[1])
    translational, coupled, rotational = labels_by_axis
    assert "A33 heave" in translational and "A11 surge" in translational
    assert "A13" not in " ".join(translational)  # identically zero, named in the title instead
    assert "A13" in axes[0].get_title(loc="left")
    assert {"A35 heave–pitch", "A53 pitch–heave", "A15 surge–pitch", "A51 pitch–surge"} <= set(coupled)
    assert rotational == ["A55 pitch"]  # the largest term is never dropped
    assert [ax.get_ylabel() for ax in axes] == ["A_ij [kg]", "A_ij [kg·m]", "A_ij [kg·m²]"]
    assert "B_ij [kg·m²/s]" in [ax.get_ylabel() for ax in _data_axes(figs["radiation_damping"])]
    assert "ω [rad/s]" in axes[-1].get_xlabel()
    # λ/L on a secondary axis, since kL gives L
    assert any(child.get_xlabel() == "λ/L" for child in axes[0].child_axes)


def test_added_mass_inf_is_a_bar_chart_not_lines(tmp_path):
    path = tmp_path / "results.nc"
    _write_radiation(path)
    fig = _figures(path)[0]["added_mass_inf"]
    axes = _data_axes(fig)
    assert all(not ax.lines and ax.patches for ax in axes)
    for ax in axes:
        assert len(_units_on(ax)) == 1
    ticks = [t.get_text() for ax in axes for t in ax.get_yticklabels()]
    assert "A33∞ heave" in ticks and "A55∞ pitch" in ticks


def test_impulse_response_panels_by_unit(tmp_path):
    path = tmp_path / "results.nc"
    _write_radiation(path)
    fig = _figures(path)[0]["impulse_response"]
    for ax in _data_axes(fig):
        assert len(_units_on(ax)) == 1
    assert [ax.get_ylabel() for ax in _data_axes(fig)][-1] == "K_ij [kg·m²/s²]"


def test_nondimensional_coefficients_use_displacement_and_length(tmp_path):
    path = tmp_path / "results.nc"
    _write_radiation(path, attrs={"displacement_mass": "826.7", "reference_length": "6.0"})
    figs, messages = _figures(path, nondimensional=True)
    axes = _data_axes(figs["added_mass"])
    assert axes[0].get_ylabel() == "A_ij/(ρ∇) [–]"
    assert axes[2].get_ylabel() == "A_ij/(ρ∇L²) [–]"
    assert axes[-1].get_xlabel().startswith("ω√(L/g)")
    a55 = next(line for line in axes[2].lines if line.get_label() == "A55 pitch")
    np.testing.assert_allclose(a55.get_ydata()[0], 5000.0 / (826.7 * 36.0), rtol=1e-12)
    b33 = next(line for line in _data_axes(figs["radiation_damping"])[0].lines if line.get_label() == "B33 heave")
    np.testing.assert_allclose(b33.get_ydata()[0], 4000.0 / 826.7 * np.sqrt(6.0 / GRAVITY), rtol=1e-12)
    assert not messages


def test_nondimensional_without_scales_falls_back_with_a_message(tmp_path):
    path = tmp_path / "results.nc"
    _write_radiation(path)
    with netCDF4.Dataset(path, "a") as nc:
        nc.delncattr("summary")
    figs, messages = _figures(path, nondimensional=True)
    axes = _data_axes(figs["added_mass"])
    assert axes[0].get_ylabel() == "A_ij [kg]"
    assert axes[-1].get_xlabel() == "ω [rad/s]"  # the frequency stays dimensional with the coefficients
    assert any("displaced mass" in m for m in messages)


def test_reference_table_drawn_as_markers_on_the_matching_panel(tmp_path):
    ref = tmp_path / "ref.csv"
    ref.write_text("# a comment line\nmesh,omega_rad_s,A33,A55,A35,B33,F3_head_abs\n"
                   "coarse,2.0,2100,5100,610,4100,100\ncoarse,4.0,2300,5500,650,4300,90\n"
                   "fine,2.0,2110,5120,612,4110,101\n")
    path = tmp_path / "results.nc"
    _write_radiation(path, reference=ref)
    axes = _data_axes(_figures(path)[0]["added_mass"])
    markers = [line for ax in axes for line in ax.lines if line.get_linestyle() == "None"]
    assert len(markers) == 6  # A33, A55, A35 × two mesh groups
    rotational = [line for line in axes[2].lines if line.get_linestyle() == "None"]
    assert {line.hydroflex_reference for line in rotational} == {"A55 ref.csv: mesh coarse", "A55 ref.csv: mesh fine"}
    np.testing.assert_allclose(rotational[0].get_ydata(), [5100, 5500])
    # the legend names each row group once, beside the curves
    legend = [t.get_text() for t in axes[2].get_legend().get_texts()]
    assert legend == ["A55 pitch", "ref.csv: mesh coarse", "ref.csv: mesh fine"]
    for ax in axes:
        assert len(_units_on(ax)) == 1


def test_reference_table_errors(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("frequency,A33\n1,2\n")
    with pytest.raises(ReferenceError, match="frequency column"):
        read_reference(str(bad))
    with pytest.raises(ReferenceError, match="not found"):
        read_reference(str(tmp_path / "none.csv"))
    short = tmp_path / "short.csv"
    short.write_text("omega,A33\n1,2\n3\n")
    with pytest.raises(ReferenceError, match="line 3"):
        read_reference(str(short))


def _write_wave_kind(path, kind):
    dofs = ["heave", "pitch"]
    with netCDF4.Dataset(path, "w", format="NETCDF4") as nc:
        nc.createDimension("time", None)
        nc.createDimension("omega", len(OMEGA))
        _labels(nc, "dof", dofs)
        _var(nc, "omega", ("omega",), "rad s-1", "radian frequency of the incident wave", OMEGA)
        _var(nc, "ka", ("omega",), "1", "ka", OMEGA**2 / GRAVITY)
        mag = np.column_stack([np.linspace(3e4, 1e4, 5), np.linspace(5e4, 2e4, 5)])
        if kind == "diffraction":
            _var(nc, "exciting_force_magnitude", ("omega", "dof"), "N m-1", "|X_j|", mag)
            _var(nc, "exciting_force_phase", ("omega", "dof"), "rad", "arg X_j", np.zeros_like(mag))
            _var(nc, "froude_krylov_magnitude", ("omega", "dof"), "N m-1", "|FK|", 0.9 * mag)
            names = [("force_heave", "N"), ("force_pitch", "N")]
        else:
            _var(nc, "rao_magnitude", ("omega", "dof"), "m m-1", "|xi_j|", mag / 3e4)
            _var(nc, "rao_phase", ("omega", "dof"), "rad", "arg xi_j", np.zeros_like(mag))
            names = [("motion_heave", "m"), ("motion_pitch", "rad")]
        t = nc.createVariable("time", "f8", ("time",))
        t.units, t.long_name = "s", "time"
        t[:] = np.linspace(0, 1, 5)
        for name, units in names:
            _var(nc, name, ("time",), units, name, np.linspace(0, 1, 5))
        nc.case_kind = kind
        nc.case_text = "case: %s\nbody: {shape: hemisphere, radius: 1.0}\nwater: {density: 1025.0}\n" % kind


def test_exciting_forces_apart_from_moments(tmp_path):
    path = tmp_path / "results.nc"
    _write_wave_kind(path, "diffraction")
    figs, _ = _figures(path)
    axes = _data_axes(figs["exciting_force"])
    assert [ax.get_ylabel() for ax in axes] == ["|X_j|/A [N/m]", "|X_j|/A [N·m/m]", "phase [deg]"]
    assert "|X3| heave" in axes[0].get_legend_handles_labels()[1]
    assert "|X5| pitch" in axes[1].get_legend_handles_labels()[1]
    for ax in axes:
        assert len(_units_on(ax)) == 1
    time_axes = _data_axes(figs["exciting_force_time"])
    assert [ax.get_ylabel() for ax in time_axes] == ["translations [N]", "rotations [N·m]"]
    nondim = _data_axes(_figures(path, nondimensional=True)[0]["exciting_force"])
    assert nondim[0].get_ylabel() == "|X_j|/(ρgA∇^(2/3)) [–]"
    volume = 2 * np.pi / 3
    np.testing.assert_allclose(nondim[0].lines[0].get_ydata()[0], 3e4 / (1025 * GRAVITY * volume ** (2 / 3)))


def test_raos_heave_over_a_and_pitch_over_ka_against_wavelength(tmp_path):
    path = tmp_path / "results.nc"
    _write_wave_kind(path, "motions")
    figs, _ = _figures(path)
    axes = _data_axes(figs["rao"])
    assert axes[0].get_legend_handles_labels()[1] == ["heave/A"]
    assert axes[1].get_legend_handles_labels()[1] == ["pitch/(kA)"]
    assert axes[-1].get_xlabel().startswith("λ/L")
    pitch = axes[1].lines[0]
    k = OMEGA**2 / GRAVITY
    np.testing.assert_allclose(pitch.get_ydata(), (np.linspace(5e4, 2e4, 5) / 3e4) / k)
    np.testing.assert_allclose(pitch.get_xdata(), 2 * np.pi / k / 2.0)  # L = 2a of the hemisphere
    motion = _data_axes(figs["motion_time"])
    assert [ax.get_ylabel() for ax in motion] == ["translations [m]", "rotations [rad]"]


def _write_beam_modes(path):
    kinds = ["rigid_heave", "rigid_pitch", "vertical_bending_2node", "vertical_bending_3node", "torsion_1node"]
    x = np.linspace(0.0, 10.0, 11)
    dofs = ["u", "v", "w", "theta_x", "theta_y", "theta_z", "warping"]
    shapes = np.zeros((len(kinds), len(x), len(dofs)))
    shapes[0, :, 2] = 1.0
    shapes[1, :, 2] = x - 5.0
    shapes[2, :, 2] = np.cos(np.pi * x / 10.0)
    shapes[3, :, 2] = np.cos(2 * np.pi * x / 10.0)
    shapes[4, :, 3] = np.sin(np.pi * x / 20.0)
    with netCDF4.Dataset(path, "w", format="NETCDF4") as nc:
        nc.createDimension("time", None)
        _labels(nc, "mode", kinds)
        nc.createDimension("node", len(x))
        _labels(nc, "dof", dofs)
        _labels(nc, "family", ["axial", "vertical_bending", "horizontal_bending", "torsion"])
        kind = nc.createVariable("mode_kind", str, ("mode",))
        for k, text in enumerate(kinds):
            kind[k] = text
        _var(nc, "natural_frequency", ("mode",), "Hz", "natural frequency of the dry mode", [0, 0, 1.5, 4.0, 6.0])
        _var(nc, "mode_shape", ("mode", "node", "dof"), "1", "mass-normalised mode shape", shapes)
        _var(nc, "node_x", ("node",), "m", "x of the beam nodes", x)
        _var(nc, "mode_energy_fraction", ("mode", "family"), "1", "share", np.eye(len(kinds), 4))
        nc.case_kind = "beam_modes"


def test_beam_mode_shapes_are_w_of_x_per_mode(tmp_path):
    path = tmp_path / "results.nc"
    _write_beam_modes(path)
    figs, _ = _figures(path)
    axes = _data_axes(figs["mode_shape"])
    assert axes[-1].get_xlabel() == "x of the beam nodes [m]"
    vertical = axes[0]
    assert vertical.get_ylabel() == "w / max|w| [–]"
    labels = vertical.get_legend_handles_labels()[1]
    assert labels[2] == "mode 3: vertical_bending_2node, 1.5 Hz"
    assert len(vertical.lines) - 1 == 4  # four vertical modes plus the zero line
    np.testing.assert_allclose(vertical.lines[2].get_xdata(), np.linspace(0.0, 10.0, 11))
    assert axes[1].get_ylabel() == "theta_x / max|theta_x| [–]"
    bars = _data_axes(figs["natural_frequency"])[0]
    assert not bars.lines and len(bars.patches) == 5
    assert "mode_energy_fraction" in figs


def test_water_entry_max_pressure_axis_holds_pascals_only(tmp_path):
    path = tmp_path / "results.nc"
    with netCDF4.Dataset(path, "w", format="NETCDF4") as nc:
        nc.createDimension("time", None)
        t = nc.createVariable("time", "f8", ("time",))
        t.units, t.long_name = "s", "time"
        t[:] = np.linspace(0, 1, 10)
        _var(nc, "max_pressure", ("time",), "Pa", "peak pressure over the section", np.linspace(0, 1e5, 10))
        _var(nc, "max_pressure_girth", ("time",), "m", "girth of the peak pressure", np.linspace(0, 0.3, 10))
        nc.case_kind = "water_entry"
    figs, _ = _figures(path)
    for name in ("max_pressure", "max_pressure_girth"):
        axes = _data_axes(figs[name])
        assert len(axes) == 1 and len(_units_on(axes[0])) == 1
    assert _units_on(_data_axes(figs["max_pressure"])[0]) == {"Pa"}
    assert _data_axes(figs["max_pressure"])[0].get_ylabel() == "peak pressure over the section [Pa]"
    assert _data_axes(figs["max_pressure_girth"])[0].get_ylabel() == "girth of the peak pressure [m]"


def test_hydroelastic_vbm_with_and_without_slamming_and_the_slamming_waterfall(tmp_path):
    path = tmp_path / "results.nc"
    t = np.linspace(0, 2, 41)
    with netCDF4.Dataset(path, "w", format="NETCDF4") as nc:
        nc.createDimension("time", None)
        tv = nc.createVariable("time", "f8", ("time",))
        tv.units, tv.long_name = "s", "time"
        tv[:] = t
        _labels(nc, "mode", ["heave", "pitch", "vertical_bending_2node"])
        _labels(nc, "cut", ["x = 1.9 m"])
        nc.createDimension("section", 3)
        _var(nc, "section_x", ("section",), "m", "x of the slamming sections", [3.8, 4.0, 4.2])
        _var(nc, "modal_coordinate", ("time", "mode"), "SI", "modal coordinate", np.zeros((41, 3)))
        _var(nc, "vertical_bending_moment", ("time", "cut"), "N m", "VBM", np.sin(t)[:, None] + 0.1)
        _var(nc, "vertical_bending_moment_without_slamming", ("time", "cut"), "N m", "VBM free", np.sin(t)[:, None])
        _var(nc, "whipping_vertical_bending_moment", ("time", "cut"), "N m", "whipping", np.full((41, 1), 0.1))
        _var(nc, "slamming_force_impact", ("time", "section"), "N m-1", "impact part", np.ones((41, 3)))
        _var(nc, "modal_slamming_force", ("time", "mode"), "SI", "modal slamming force", np.ones((41, 3)))
        nc.case_kind = "hydroelastic"
    figs, _ = _figures(path)
    vbm = _data_axes(figs["vertical_bending_moment"])
    assert len(vbm) == 1
    labels = [line.get_label() for line in vbm[0].lines]
    assert labels == ["total", "without slamming", "whipping (difference)"]
    assert len(_data_axes(figs["slamming_force_waterfall"])[0].lines) == 3
    modal = _data_axes(figs["modal_slamming_force"])
    assert len(modal) == 1 and modal[0].get_title(loc="left") == "vertical_bending_2node"
    # not drawn a second time by the generic time-series plots
    assert "whipping_vertical_bending_moment" not in figs


def test_motions_sectional_loads_per_frequency_sorted_and_the_vbm_series(tmp_path):
    path = tmp_path / "results.nc"
    t = np.linspace(0, 2, 41)
    omega = [4.3, 3.3, 3.7]  # not in order, as a case may list them
    with netCDF4.Dataset(path, "w", format="NETCDF4") as nc:
        nc.createDimension("time", None)
        tv = nc.createVariable("time", "f8", ("time",))
        tv.units, tv.long_name = "s", "time"
        tv[:] = t
        nc.createDimension("omega", 3)
        _var(nc, "omega", ("omega",), "rad s-1", "wave frequency", omega)
        _labels(nc, "cut", ["x = 1.9 m", "x = 2.5 m"])
        _var(nc, "cut_x", ("cut",), "m", "x of the cuts", [1.9, 2.5])
        for name, units in (("vertical_bending_moment_rao_magnitude", "N m m-1"),
                            ("vertical_shear_force_rao_magnitude", "N m-1")):
            _var(nc, name, ("omega", "cut"), units, name, np.outer(omega, [1.0, 2.0]))
        _var(nc, "vertical_bending_moment", ("time", "cut"), "N m", "VBM", np.outer(np.sin(t), [1.0, 2.0]))
        _var(nc, "motion_heave", ("time",), "m", "heave displacement", 0.01 * np.sin(t))
        nc.case_kind = "motions"
    figs, _ = _figures(path)
    rao = _data_axes(figs["sectional_load_rao"])
    assert len(rao) == 2 and [len(ax.lines) for ax in rao] == [2, 2]
    assert _units_on(rao[0]) == {"N m m-1"} and _units_on(rao[1]) == {"N m-1"}
    x = rao[0].lines[0].get_xdata()
    assert list(x) == sorted(x)  # lambda/L ascending
    assert len(_data_axes(figs["vertical_bending_moment"])) == 2
    assert "cut_x" not in figs


def test_hydroelastic_sensor_forces_with_their_impact_part_and_the_peak_averages(tmp_path):
    path = tmp_path / "results.nc"
    t = np.linspace(0, 2, 41)
    force = np.stack([np.sin(t), 2 * np.sin(t), np.full(41, np.nan)], axis=1)
    pressure = np.stack([np.cos(t), np.cos(t), 1e3 * np.cos(t)], axis=1)
    with netCDF4.Dataset(path, "w", format="NETCDF4") as nc:
        nc.createDimension("time", None)
        tv = nc.createVariable("time", "f8", ("time",))
        tv.units, tv.long_name = "s", "time"
        tv[:] = t
        _labels(nc, "mode", ["heave", "pitch"])
        _var(nc, "modal_coordinate", ("time", "mode"), "SI", "modal coordinate", np.zeros((41, 2)))
        _labels(nc, "sensor", ["F2", "F1", "P1"])
        kind = nc.createVariable("sensor_kind", str, ("sensor",))
        for k, text in enumerate(["force", "force", "pressure"]):
            kind[k] = text
        _var(nc, "sensor_x", ("sensor",), "m", "sensor x", [4.2, 4.0, 4.1])
        _var(nc, "sensor_girth", ("sensor",), "m", "girth", [0.2, 0.3, 0.25])
        for part in ("", "_impact", "_added_mass", "_hydrostatic"):
            _var(nc, "sensor_force" + part, ("time", "sensor"), "N", "force", force)
            _var(nc, "sensor_pressure" + part, ("time", "sensor"), "Pa", "pressure", pressure)
        _var(nc, "sensor_peak_mean3", ("sensor",), "N or Pa", "peak mean", [2.0, 1.0, 1e3])
        _var(nc, "sensor_peak_mean3_impact", ("sensor",), "N or Pa", "peak mean, impact", [1.5, 0.8, 9e2])
        nc.case_kind = "hydroelastic"
    figs, _ = _figures(path)
    forces = _data_axes(figs["sensor_force"])
    assert len(forces) == 2  # the two force panels, ordered by x
    assert [ax.get_title(loc="left") for ax in forces] == ["F1 at x = 4 m", "F2 at x = 4.2 m"]
    assert [line.get_label() for line in forces[0].lines] == ["GWM (total)", "GWM (impact)"]
    assert all(_units_on(ax) == {"N"} for ax in forces)
    pressures = _data_axes(figs["sensor_pressure"])
    assert len(pressures) == 1 and _units_on(pressures[0]) == {"Pa"}
    bars = _data_axes(figs["sensor_peak_mean3"])
    assert [_units_on(ax) for ax in bars] == [{"N"}, {"Pa"}]  # one unit per axis
    heights = [p.get_height() for p in bars[0].patches]
    assert heights == [1.0, 2.0, 0.8, 1.5]  # total then impact, sensors ordered by x
    # not drawn again by the generic plots
    assert not any(name.startswith("sensor_") and name not in ("sensor_force", "sensor_pressure",
                                                               "sensor_peak_mean3") for name in figs)


def test_plot_results_writes_pngs_and_main_passes_the_flag(tmp_path):
    path = tmp_path / "results.nc"
    _write_radiation(path, attrs={"displacement_mass": "826.7"})
    out = tmp_path / "plots"
    assert hplot.main([str(path), "-o", str(out), "--nondimensional"]) == 0
    names = sorted(os.listdir(out))
    assert names == ["added_mass.png", "added_mass_inf.png", "impulse_response.png", "radiation_damping.png"]

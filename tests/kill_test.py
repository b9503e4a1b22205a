#!/usr/bin/python3
"""Kill tests of `hydroflex run` (ctest `cli_kill`, label integration; docs/developer/results-file.md).

1. SIGKILL at random moments of a water-entry run: every time, results.nc opens with netCDF4 (the
   library xarray uses) and with `ncdump -h`, says status = "incomplete" (or is the run's
   "complete" file when the run had ended), holds contiguous steps from t = 0, and no result of an
   earlier run is left saying "complete".
2. Two runs into one folder: the second stops with exit 2 and a message naming the lock.
3. A diffraction run killed once its first frequency is in results.nc, then `run --resume`: the
   frequencies and every variable equal (bitwise) those of an uninterrupted run.
4. The same for a hull `motions` run in waves (the ship path, a coarse Wigley hull), and a changed
   case refused on --resume with the key.
5. Radiation runs (built-in hemisphere, Wigley hull) killed once their first impulse response is in
   results.nc: the file opens, says status = "incomplete" and holds that impulse; `run --resume`
   marches only the other impulses and ends with the results (bitwise) of an uninterrupted run.
6. Free decays (built-in hemisphere; Wigley hull at Fn 0.3) and a Wigley hull in an irregular sea,
   free (`motions`) and fixed (`diffraction`: its force records), killed part-way through their steps,
   with a short flush interval: the killed file holds the steps flushed so far, and `run --resume`
   continues from its last checkpoint to the results (bitwise) of an uninterrupted run.
7. The same for the coupled flexible ship with `structure.model: beam` (Variant A: Newmark on the
   beam's nodal DOFs, the Aitken fixed point per step): a flexible Wigley bow slam with
   `split_whipping` (the ship, its twin without slamming, the GWM sections' events).

Items 1-6 run without arguments (ctest `cli_kill`); item 7 with the argument `hydroelastic_beam`
(ctest `cli_kill_hydroelastic_beam`).

Environment: HYDROFLEX_CLI (the CLI), HYDROFLEX_KILLS (default 12).
"""
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import netCDF4
import numpy as np

CLI = os.environ.get("HYDROFLEX_CLI", "build/ci/app/hydroflex")
CASE = """case: water_entry
water: {density: 1025.0}
section: {shape: wedge, deadrise_deg: 30, half_breadth: 0.5}
motion: {type: constant_velocity, velocity: 1.0, duration: 0.15, time_step: 0.000001}
"""


def check_results(out, trial):
    path = os.path.join(out, "results.nc")
    if not os.path.exists(path):
        return "absent"
    dump = subprocess.run(["ncdump", "-h", path], capture_output=True, text=True)
    assert dump.returncode == 0, f"trial {trial}: ncdump cannot read results.nc: {dump.stderr}"
    with netCDF4.Dataset(path) as ds:
        status = ds.getncattr("status")
        assert status in ("incomplete", "complete"), f"trial {trial}: status {status}"
        if "time" in ds.variables:
            t = ds["time"][:]
            h = ds["penetration"][:]
            assert len(h) == len(t)
            if len(t) > 1:
                assert np.all(np.diff(t) > 0), f"trial {trial}: times not increasing"
                assert abs(t[0]) < 1e-12, f"trial {trial}: first step at t = {t[0]}"
    return status


def main():
    if sys.argv[1:] == ["hydroelastic_beam"]:  # ctest cli_kill_hydroelastic_beam: item 7 alone
        work = tempfile.mkdtemp(prefix="hydroflex_kill_")
        resume_hydroelastic_beam(work)
        shutil.rmtree(work)
        return 0
    kills = int(os.environ.get("HYDROFLEX_KILLS", "12"))
    work = tempfile.mkdtemp(prefix="hydroflex_kill_")
    case = os.path.join(work, "case.yaml")
    with open(case, "w") as f:
        f.write(CASE)
    out = os.path.join(work, "out")
    rng = random.Random(11)
    seen = {}
    for trial in range(kills):
        run = subprocess.Popen([CLI, "run", case, "-o", out, "-q"], stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
        time.sleep(rng.uniform(0.05, 3.0))
        run.send_signal(signal.SIGKILL)
        run.wait()
        status = check_results(out, trial)
        seen[status] = seen.get(status, 0) + 1
        leftovers = [n for n in os.listdir(out) if n.endswith(".part") or n.endswith(".keep")]
        assert not leftovers, f"trial {trial}: left {leftovers}"
    print(f"{kills} SIGKILLs of `hydroflex run`: results.nc readable every time ({seen})")

    # Two runs into one folder: a first run long enough (1.5 million steps, seconds) to still hold
    # the lock when the second starts; retried when it ended before the second run got there.
    long_case = os.path.join(work, "long.yaml")
    with open(long_case, "w") as f:
        f.write(CASE.replace("time_step: 0.000001", "time_step: 0.0000001"))
    for attempt in range(5):
        first = subprocess.Popen([CLI, "run", long_case, "-o", out, "-q"], stdout=subprocess.DEVNULL,
                                 stderr=subprocess.DEVNULL)
        deadline = time.time() + 30
        while time.time() < deadline and first.poll() is None:  # until it holds the lock (its pid)
            lock_path = os.path.join(out, ".hydroflex.lock")
            if os.path.exists(lock_path):
                with open(lock_path) as lock:
                    if lock.read().strip() == str(first.pid):
                        break
            time.sleep(0.05)
        second = subprocess.run([CLI, "run", case, "-o", out], capture_output=True, text=True)
        still_running = first.poll() is None
        first.send_signal(signal.SIGKILL)
        first.wait()
        if still_running:
            break
    assert still_running, "the first run ended before the second started, five times"
    assert second.returncode == 2, f"second run exited {second.returncode}: {second.stderr}"
    assert "in use by another hydroflex run" in second.stderr, second.stderr
    print("a second run into the same folder: exit 2,", second.stderr.strip().splitlines()[-1])
    resume_diffraction(work)
    resume_hull_motions(work)
    resume_radiation(work)
    resume_decays(work)
    shutil.rmtree(work)
    return 0


DIFFRACTION = """case: diffraction
body: {shape: hemisphere, radius: 1.0}
dofs: [heave]
water: {density: 1000.0}
panels: {azimuth: 32, polar: 8}
free_surface: {outer_radius: 40.0}
waves: {amplitude: 0.02, heading_deg: 0.0, ka: [0.3, 0.4, 0.5, 0.6, 0.8, 1.0], ramp_periods: 2, fit_periods: 3}
"""


# A Wigley hull (L = 1 m) on the coarse ship-path mesh of hull_waves_test.cpp: in head seas, five
# wavelengths (12 periods each); radiation, three impulse dofs of one parity group.
WIGLEY = """hull: {wigley: {form: classic, length: 1.0, beam: 0.1, draft: 0.0625, freeboard: 0.0625, stations: 40, rows: 8}}
condition: {draft: 0.0625, vcg: 0.0}
water: {density: 1000.0}
panels: {stations: 24, girth: 6}
free_surface: {upstream_lengths: 2.0, downstream_lengths: 2.0, side_lengths: 2.0, damping_lengths: 1.0,
               panels_per_length: 12, num_side: 12}
"""
HULL_MOTIONS = "case: motions\n" + WIGLEY + """dofs: [heave, pitch]
waves: {amplitude: 0.0005, heading_deg: 180, wavelength_ratios: [1.0, 1.25, 1.5, 1.75, 2.0], ramp_periods: 6,
        fit_periods: 6}
"""
HULL_RADIATION = "case: radiation\n" + WIGLEY + """dofs: [surge, heave, pitch]
frequencies: [4.0, 6.0, 8.0]
"""

# Free decays of 4 000 steps: the hemisphere in heave; the Wigley hull at Fn 0.3 in heave and pitch.
DECAY = """case: motions
body: {shape: hemisphere, radius: 1.0}
dofs: [heave]
panels: {azimuth: 64, polar: 16}
free_surface: {outer_radius: 20.0}
decay: {dof: heave, initial: 0.05}
time: {time_step: 0.005, duration: 20.0}
"""
HULL_DECAY = "case: motions\n" + WIGLEY + """dofs: [heave, pitch]
froude_number: 0.3
decay: {dof: heave, initial: 0.004}
time: {time_step: 0.005, duration: 20.0}
"""
# The Wigley hull at zero speed in a JONSWAP head sea (the sea run takes the decay's path; its
# spectra are written after the last step, from the whole record).
HULL_SEA = "case: motions\n" + WIGLEY + """dofs: [heave, pitch]
waves: {spectrum: jonswap, hs: 0.004, tp: 1.0, components: 200, seed: 3}
time: {time_step: 0.005, duration: 20.0}
"""
HULL_DIFFRACTION_SEA = HULL_SEA.replace("case: motions", "case: diffraction")

# A hemisphere with two impulse dofs in two parity groups: the second group's assembly and marching
# come after the first impulse is written.
RADIATION = """case: radiation
body: {shape: hemisphere, radius: 1.0}
dofs: [surge, heave]
panels: {azimuth: 32, polar: 8}
free_surface: {outer_radius: 20.0}
time: {duration: 20.0}
frequencies: [1.0, 2.0, 3.0]
"""


# The flexible Wigley of hydroelastic_case_test (a uniform beam of its displacement, dry 2-node 6 Hz)
# as Variant A in a steep head wave with bow slamming and split_whipping: 401 steps.
HYDROELASTIC_BEAM = """case: hydroelastic
hull: {wigley: {form: classic, length: 1.0, beam: 0.1, draft: 0.0625, freeboard: 0.0625, stations: 40, rows: 8}}
condition: {draft: 0.0625}
water: {density: 1000.0}
panels: {stations: 24, girth: 6}
free_surface: {upstream_lengths: 1.5, downstream_lengths: 1.5, side_lengths: 1.5, damping_lengths: 0.75,
               panels_per_length: 12, num_side: 10}
structure:
  model: beam
  beam:
    x_aft: -0.5
    length: 1.0
    elements: 20
    ends: free
    sections: [{x: -0.5, mass_per_length: 2.7778, bending_stiffness_vertical: 10.0, neutral_axis_z: 0.0}]
    target_two_node_frequency: 6.0
  elastic_modes: 2
  damping_ratio: 0.02
sectional_loads: {cuts_x: [0.0, 0.25]}
time: {time_step: 0.0025, duration: 1.0}
waves: {height: 0.1, period: 0.8, heading_deg: 180, ramp_periods: 0.5}
slamming: {sections: 5, x_range: [0.3, 0.48], contact_points: 30}
split_whipping: true
"""


def records(path, dimension="omega"):
    try:
        with netCDF4.Dataset(path) as ds:
            return ds.dimensions[dimension].size if dimension in ds.dimensions else 0
    except (OSError, KeyError):
        return 0


def run_killed(case, out, dimension, at_least=1, env=None):
    """Starts a run and kills it once results.nc holds `at_least` records of `dimension`; returns
    the records."""
    run = subprocess.Popen([CLI, "run", case, "-o", out, "-q", "--threads", "1"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    while run.poll() is None and records(os.path.join(out, "results.nc"), dimension) < at_least:
        time.sleep(0.005)
    run.send_signal(signal.SIGKILL)
    run.wait()
    return records(os.path.join(out, "results.nc"), dimension)


def assert_same_results(resumed_dir, whole_dir, what):
    with netCDF4.Dataset(os.path.join(resumed_dir, "results.nc")) as a, \
            netCDF4.Dataset(os.path.join(whole_dir, "results.nc")) as b:
        assert a.status == "complete", f"{what}: status {a.status}"
        assert set(a.variables) == set(b.variables), f"{what}: {set(a.variables) ^ set(b.variables)}"
        for name in b.variables:
            if b[name].dtype == str:
                continue
            x, y = a[name][:], b[name][:]
            assert x.shape == y.shape, f"{what}: {name}: {x.shape} vs {y.shape}"
            assert np.array_equal(np.asarray(x), np.asarray(y), equal_nan=True), f"{what}: {name} differs"


def resume_and_compare(work, name, text, dimension, total, at_least=1, env=None):
    """Kill after `at_least` records of `dimension` (of `total`), resume, compare with a whole run."""
    case = os.path.join(work, name + ".yaml")
    with open(case, "w") as f:
        f.write(text)
    killed = os.path.join(work, name + "_killed")
    whole = os.path.join(work, name + "_whole")
    started = time.time()
    done = run_killed(case, killed, dimension, at_least, env)
    # Records many polls apart (5 ms): the kill after the first record lands before the last one
    # (on a coarser mesh the remaining diffraction frequencies could all finish between two polls).
    assert 1 <= done < total, f"{name}: {done} of {total} records at the kill"
    with netCDF4.Dataset(os.path.join(killed, "results.nc")) as ds:
        assert ds.status == "incomplete", f"{name}: killed file says {ds.status}"
    resumed = subprocess.run([CLI, "run", case, "-o", killed, "-q", "--threads", "1", "--resume"],
                             capture_output=True, text=True, env=env)
    assert resumed.returncode == 0, resumed.stderr
    uninterrupted = subprocess.run([CLI, "run", case, "-o", whole, "-q", "--threads", "1"],
                                   capture_output=True, text=True)
    assert uninterrupted.returncode == 0, uninterrupted.stderr
    assert_same_results(killed, whole, name)
    print(f"{name} killed after {done} of {total} {dimension} records and resumed: identical to the "
          f"uninterrupted run ({time.time() - started:.1f} s)")
    return case, killed


def resume_diffraction(work):
    resume_and_compare(work, "diffraction", DIFFRACTION, "omega", 6)


def resume_hull_motions(work):
    case, killed = resume_and_compare(work, "hull_motions", HULL_MOTIONS, "omega", 5)
    # A changed case is refused, naming the key (checked before the file's status).
    changed = case.replace(".yaml", "_changed.yaml")
    with open(changed, "w") as f:
        f.write(HULL_MOTIONS.replace("ramp_periods: 6", "ramp_periods: 7"))
    refused = subprocess.run([CLI, "run", changed, "-o", killed, "-q", "--resume"],
                             capture_output=True, text=True)
    assert refused.returncode == 2, refused.stderr
    assert "waves.ramp_periods" in refused.stderr, refused.stderr
    print("hull motions: --resume of a changed case refused:", refused.stderr.strip().splitlines()[-1])


def resume_radiation(work):
    resume_and_compare(work, "radiation", RADIATION, "impulse", 2)
    resume_and_compare(work, "hull_radiation", HULL_RADIATION, "impulse", 3)


def resume_decays(work):
    # A flush (and a checkpoint) every 20 ms: the kill lands after several checkpoints, and the
    # steps written after the last one are dropped and marched again.
    env = dict(os.environ, HYDROFLEX_FLUSH_INTERVAL_S="0.02")
    for name, text in (("decay", DECAY), ("hull_decay", HULL_DECAY), ("hull_sea", HULL_SEA),
                       ("hull_diffraction_sea", HULL_DIFFRACTION_SEA)):
        _, killed = resume_and_compare(work, name, text, "time", 4001, at_least=1000, env=env)
        with netCDF4.Dataset(os.path.join(killed, "results.nc")) as ds:  # continued, not started over
            assert 1000 <= ds.getncattr("resumed_at_step") < 4001, f"{name}: {ds.getncattr('resumed_at_step')}"


def resume_hydroelastic_beam(work):
    env = dict(os.environ, HYDROFLEX_FLUSH_INTERVAL_S="0.02")
    _, killed = resume_and_compare(work, "hydroelastic_beam", HYDROELASTIC_BEAM, "time", 401, at_least=100,
                                   env=env)
    # Continued from its last checkpoint, not started over. Records are flushed at the end of a step
    # when a flush is due, the checkpoint is taken at the start of one, so the last checkpoint may
    # lie some steps before the last flushed record (the records after it are marched again).
    with netCDF4.Dataset(os.path.join(killed, "results.nc")) as ds:
        assert 1 <= ds.getncattr("resumed_at_step") < 401, ds.getncattr("resumed_at_step")


if __name__ == "__main__":
    sys.exit(main())

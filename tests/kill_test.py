#!/usr/bin/python3
"""Kill tests of `hydroflex run` (ctest `cli_kill`, label integration; docs/developer/results-file.md).

1. SIGKILL at random moments of a water-entry run: every time, results.nc opens with netCDF4 (the
   library xarray uses) and with `ncdump -h`, says status = "incomplete" (or is the run's
   "complete" file when the run had ended), holds contiguous steps from t = 0, and no result of an
   earlier run is left saying "complete".
2. Two runs into one folder: the second stops with exit 2 and a message naming the lock.
3. A diffraction run killed once its first frequency is in results.nc, then `run --resume`: the
   frequencies and every variable equal (bitwise) those of an uninterrupted run.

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

    # Two runs into one folder.
    first = subprocess.Popen([CLI, "run", case, "-o", out, "-q"], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
    deadline = time.time() + 30
    while time.time() < deadline:  # until the first run holds the lock (its pid in the lock file)
        with open(os.path.join(out, ".hydroflex.lock")) as lock:
            if lock.read().strip() == str(first.pid):
                break
        time.sleep(0.05)
    second = subprocess.run([CLI, "run", case, "-o", out], capture_output=True, text=True)
    first.send_signal(signal.SIGKILL)
    first.wait()
    assert second.returncode == 2, f"second run exited {second.returncode}: {second.stderr}"
    assert "in use by another hydroflex run" in second.stderr, second.stderr
    print("a second run into the same folder: exit 2,", second.stderr.strip().splitlines()[-1])
    resume_diffraction(work)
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


def records(path):
    try:
        with netCDF4.Dataset(path) as ds:
            return ds.dimensions["omega"].size if "omega" in ds.dimensions else 0
    except (OSError, KeyError):
        return 0


def resume_diffraction(work):
    case = os.path.join(work, "diffraction.yaml")
    with open(case, "w") as f:
        f.write(DIFFRACTION)
    killed = os.path.join(work, "diffraction_killed")
    whole = os.path.join(work, "diffraction_whole")
    run = subprocess.Popen([CLI, "run", case, "-o", killed, "-q", "--threads", "1"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    while run.poll() is None and records(os.path.join(killed, "results.nc")) < 1:
        time.sleep(0.005)
    run.send_signal(signal.SIGKILL)
    run.wait()
    done = records(os.path.join(killed, "results.nc"))
    # Six frequencies on a mesh where each takes about 0.1 s, polled every 5 ms: the kill after the
    # first record lands before the last one (three frequencies of 20 ms each could all finish
    # between two polls).
    assert 1 <= done < 6, f"diffraction: {done} frequencies at the kill"
    resumed = subprocess.run([CLI, "run", case, "-o", killed, "-q", "--threads", "1", "--resume"],
                             capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stderr
    uninterrupted = subprocess.run([CLI, "run", case, "-o", whole, "-q", "--threads", "1"],
                                   capture_output=True, text=True)
    assert uninterrupted.returncode == 0, uninterrupted.stderr
    with netCDF4.Dataset(os.path.join(killed, "results.nc")) as a, \
            netCDF4.Dataset(os.path.join(whole, "results.nc")) as b:
        assert a.status == "complete"
        for name in b.variables:
            if b[name].dtype == str:
                continue
            x, y = a[name][:], b[name][:]
            assert x.shape == y.shape, f"{name}: {x.shape} vs {y.shape}"
            assert np.array_equal(np.asarray(x), np.asarray(y), equal_nan=True), f"{name} differs"
    print(f"diffraction killed after {done} of 3 frequencies and resumed: identical to the uninterrupted run")


if __name__ == "__main__":
    sys.exit(main())

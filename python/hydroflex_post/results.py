"""Open results.nc files and group their variables for plotting."""

from __future__ import annotations

import os


class ResultsError(Exception):
    """The results file is missing, unreadable or not a hydroflex results file."""


def open_results(path):
    """Open a hydroflex results.nc as an xarray.Dataset (values loaded, file closed).

    Raises ResultsError when the file is missing or not NetCDF.
    """
    if not os.path.exists(path):
        raise ResultsError(f"{path}: results file not found")
    try:
        import xarray as xr
    except ImportError as exc:  # pragma: no cover - Debian's python3-xarray is a dependency
        raise ResultsError("python3-xarray is not installed (run scripts/install-deps)") from exc
    try:
        with xr.open_dataset(path, decode_times=False, mask_and_scale=True) as ds:
            return ds.load()
    except (OSError, ValueError) as exc:
        raise ResultsError(f"{path}: cannot read as NetCDF: {exc}") from exc


def variable_groups(ds):
    """Group variables for plotting: a variable whose name is another's name plus `_suffix`
    joins that variable's group (vertical_force, vertical_force_impact, … → one plot) when both
    have the same dimensions and units (max_pressure_girth in m stays apart from max_pressure in Pa).

    Returns a list of (group name, [variable names]) in file order; only variables with data.
    Label coordinates (string variables) are left out.
    """
    names = [n for n in ds.data_vars if ds[n].dtype.kind in "fiu"]
    groups: dict[str, list[str]] = {}
    order: list[str] = []
    for name in names:
        head = None
        for other in names:
            if (other != name and name.startswith(other + "_") and ds[other].dims == ds[name].dims
                    and ds[other].attrs.get("units") == ds[name].attrs.get("units")):
                if head is None or len(other) < len(head):
                    head = other
        key = head if head is not None else name
        if key not in groups:
            groups[key] = []
            order.append(key)
        groups[key].append(name)
    return [(k, groups[k]) for k in order]

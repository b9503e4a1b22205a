"""Post-processing of hydroflex results (runs on Debian's /usr/bin/python3).

    >>> import hydroflex_post
    >>> ds = hydroflex_post.open_results("out/demo/results.nc")   # xarray.Dataset
    >>> ds["vertical_force"].attrs["units"]
    'N m-1'

`open_results` returns an xarray.Dataset with the file's dimensions (time, section, sensor, mode,
…), `units`/`long_name` attributes on every variable and the run metadata (hydroflex version, git
hash, resolved case, status) in `ds.attrs`. `hydroflex_post.plot` draws the PNG plots that
`hydroflex plot` makes. `hydroflex_post.whipping` measures the whipping ring each slam adds in a
regular-wave run (docs/theory/statistics.md §8).
"""

from .results import open_results, variable_groups, ResultsError  # noqa: F401

__all__ = ["open_results", "variable_groups", "ResultsError"]

"""Reference tables overlaid on the frequency-domain plots (case key `reference: file.csv`).

Layout (docs/user/plots.md): lines starting with '#' and blank lines are comments; the first other
line is the header; cells are separated by commas.
- frequency: one column `omega` or `omega_rad_s` (rad/s), `kL` (ω²L/g) or `lambda_over_L` (λ/L);
- quantities: `Aij`, `Bij` (i = force, j = motion, 1…6 = surge…yaw; SI: kg, kg m, kg m², kg/s, …),
  `Fj_abs` and `Fj_phase_deg` (exciting force per m of wave amplitude), `RAOj` and
  `RAOj_phase_deg` (|ξ_j|/A: m/m, rad/m for rotations); a tag between the name and the suffix
  (`F3_head_abs`, `RAO5_follow`) names a variant (a heading), drawn as its own series;
- any column whose cells are not numbers (e.g. `mesh`) splits the rows into groups, one marker each.
"""

from __future__ import annotations

import csv
import math
import os
import re
from dataclasses import dataclass, field

FREQUENCY_COLUMNS = ("omega", "omega_rad_s", "kL", "lambda_over_L")
_COEFFICIENT = re.compile(r"^([AB])([1-6])([1-6])$")
_FORCE = re.compile(r"^F([1-6])(?:_([A-Za-z0-9]+))?_(abs|phase_deg)$")
_RAO = re.compile(r"^RAO([1-6])(?:_([A-Za-z0-9]+?))?(_phase_deg)?$")


class ReferenceError(Exception):
    """The reference table cannot be used (missing, no frequency column, bad cell)."""


@dataclass
class ReferenceSeries:
    """One quantity of one row group: omega (rad/s) and values, in the table's SI units."""

    group: str
    omega: list[float]
    values: list[float]


@dataclass
class ReferenceTable:
    path: str
    # key: ("A", i, j) | ("B", i, j) | ("F", j, tag, "abs"|"phase_deg") | ("RAO", j, tag, "abs"|"phase_deg")
    series: dict[tuple, list[ReferenceSeries]] = field(default_factory=dict)

    @property
    def label(self):
        return os.path.basename(self.path)

    def get(self, key):
        return self.series.get(key, [])

    def tags(self, kind, j, part):
        return sorted({k[2] for k in self.series if k[0] == kind and k[1] == j and k[3] == part},
                      key=lambda t: (t is not None, t or ""))


def _float(cell):
    try:
        return float(cell)
    except ValueError:
        return None


def _quantity_key(name):
    m = _COEFFICIENT.match(name)
    if m:
        return (m.group(1), int(m.group(2)), int(m.group(3)))
    m = _FORCE.match(name)
    if m:
        return ("F", int(m.group(1)), m.group(2), m.group(3))
    m = _RAO.match(name)
    if m:
        return ("RAO", int(m.group(1)), m.group(2), "phase_deg" if m.group(3) else "abs")
    return None


def read_reference(path, length=None, gravity=9.81):
    """Read a reference table; frequencies become ω (rad/s) (kL and λ/L need `length`)."""
    if not os.path.isfile(path):
        raise ReferenceError(f"{path}: reference table not found")
    with open(path, newline="", encoding="utf-8", errors="replace") as f:
        lines = [(n + 1, line) for n, line in enumerate(f) if line.strip() and not line.lstrip().startswith("#")]
    if not lines:
        raise ReferenceError(f"{path}: no header line")
    rows = list(csv.reader([line for _, line in lines]))
    header = [h.strip() for h in rows[0]]
    frequency = next((c for c in FREQUENCY_COLUMNS if c in header), None)
    if frequency is None:
        raise ReferenceError(f"{path}: line {lines[0][0]}: expected a frequency column "
                             f"({', '.join(FREQUENCY_COLUMNS)}), found {', '.join(header)}")
    if frequency in ("kL", "lambda_over_L") and not length:
        raise ReferenceError(f"{path}: column {frequency} needs the length L, which the results do not give")
    data = rows[1:]
    numeric = [all(_float(r[c]) is not None for r in data if c < len(r)) for c in range(len(header))]
    group_columns = [c for c in range(len(header)) if not numeric[c]]
    quantities = {c: _quantity_key(h) for c, h in enumerate(header) if numeric[c] and _quantity_key(h)}
    fcol = header.index(frequency)
    table = ReferenceTable(path=path)
    for (line_number, _), row in zip(lines[1:], data):
        if len(row) != len(header):
            raise ReferenceError(f"{path}: line {line_number}: expected {len(header)} cells, found {len(row)}")
        x = _float(row[fcol])
        if frequency == "kL":
            omega = math.sqrt(x * gravity / length) if x > 0 else math.nan
        elif frequency == "lambda_over_L":
            omega = math.sqrt(2 * math.pi * gravity / (x * length)) if x > 0 else math.nan
        else:
            omega = x
        group = ", ".join(f"{header[c]} {row[c].strip()}" for c in group_columns)
        for c, key in quantities.items():
            series_list = table.series.setdefault(key, [])
            target = next((s for s in series_list if s.group == group), None)
            if target is None:
                target = ReferenceSeries(group, [], [])
                series_list.append(target)
            target.omega.append(omega)
            target.values.append(_float(row[c]))
    if not table.series:
        raise ReferenceError(f"{path}: no quantity column (Aij, Bij, Fj_abs, Fj_phase_deg, RAOj) in "
                             f"{', '.join(header)}")
    return table

"""Scales for non-dimensional seakeeping coefficients: ρ, g, the length L and the displaced mass ρ∇.

Read, first found wins, from
1. global attributes of results.nc (numbers or numeric text): `water_density` (kg m-3), `gravity`
   (m s-2), `reference_length` (m, the L of kL), `displaced_volume` (m3) or `displacement_mass`
   (kg), each also accepted with its unit suffix (`reference_length_m`, `displaced_volume_m3`,
   `displacement_mass_kg`, `water_density_kg_m3`, `gravity_m_s2`);
2. the resolved case in `case_text` (water.density, water.gravity; the built-in hemisphere's
   body.radius a gives L = 2a, the waterline length, and ∇ = 2πa³/3);
3. the run summary (`summary`: "L = … m, displacement … kg" of the hull radiation run) and the
   kL or ka coordinate (L = kL·g/ω², the writer's definition; a = ka·g/ω², L = 2a).
What stays unknown is None; the plots then stay dimensional for the quantities that need it.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

STANDARD_GRAVITY = 9.81  # m/s², core::kGravity: the value the case reader defaults to


@dataclass
class Scales:
    density: float | None = None  # ρ, kg/m³
    gravity: float | None = None  # g, m/s²
    length: float | None = None  # L, m
    displacement_mass: float | None = None  # ρ∇, kg
    notes: list[str] = field(default_factory=list)  # where each came from, for the figure text

    @property
    def volume(self):
        if self.displacement_mass is None or self.density is None:
            return None
        return self.displacement_mass / self.density

    @property
    def g(self):
        return self.gravity if self.gravity is not None else STANDARD_GRAVITY


def _number(value):
    try:
        x = float(str(value).strip())
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) and x > 0 else None


def _attribute(attrs, names):
    for name in names:
        if name in attrs:
            x = _number(attrs[name])
            if x is not None:
                return x, name
    return None, None


def _case_tree(attrs):
    text = attrs.get("case_text")
    if not text:
        return {}
    try:
        import yaml

        tree = yaml.safe_load(str(text))
    except Exception:  # noqa: BLE001 - an unreadable case text only means fewer scales
        return {}
    return tree if isinstance(tree, dict) else {}


def _get(tree, *keys):
    node = tree
    for key in keys:
        if not isinstance(node, dict) or key not in node:
            return None
        node = node[key]
    return _number(node)


def ship_scales(ds):
    """The Scales of a results Dataset (see the module doc for the sources)."""
    # Global attributes, and the scalar variables of hull runs (waterline_length, displacement_mass).
    attrs = dict(ds.attrs)
    for name, variable in ds.variables.items():
        if variable.ndim == 0 and name not in attrs:
            try:
                attrs[name] = float(variable.values)
            except (TypeError, ValueError):
                pass
    s = Scales()
    tree = _case_tree(attrs)

    s.density, src = _attribute(attrs, ["water_density", "water_density_kg_m3", "density"])
    if s.density is None and _get(tree, "water", "density") is not None:
        s.density, src = _get(tree, "water", "density"), "case water.density"
    if s.density is not None:
        s.notes.append(f"ρ = {s.density:g} kg/m³ ({src})")

    s.gravity, src = _attribute(attrs, ["gravity", "gravity_m_s2"])
    if s.gravity is None and _get(tree, "water", "gravity") is not None:
        s.gravity, src = _get(tree, "water", "gravity"), "case water.gravity"

    s.length, src = _attribute(attrs, ["reference_length", "reference_length_m", "waterline_length",
                                       "waterline_length_m"])
    radius = _get(tree, "body", "radius")
    if s.length is None and radius is not None:
        s.length, src = 2.0 * radius, "2a, hemisphere waterline diameter"
    summary = str(attrs.get("summary", ""))
    if s.length is None:
        m = re.search(r"\bL = ([0-9.eE+-]+) m", summary)
        if m and _number(m.group(1)):
            s.length, src = _number(m.group(1)), "run summary"
    if s.length is None and "kL" in ds.variables and "omega" in ds.variables:
        kl, omega = ds["kL"].values, ds["omega"].values
        if len(kl) and omega[0] > 0 and kl[0] > 0:
            s.length, src = float(kl[0] * s.g / omega[0] ** 2), "kL·g/ω²"
    if s.length is None and radius is None and "ka" in ds.variables and "omega" in ds.variables:
        ka, omega = ds["ka"].values, ds["omega"].values
        if len(ka) and omega[0] > 0 and ka[0] > 0:
            radius = float(ka[0] * s.g / omega[0] ** 2)
            s.length, src = 2.0 * radius, "2a, a = ka·g/ω²"
    if s.length is not None:
        s.notes.append(f"L = {s.length:.4g} m ({src})")

    volume, src = _attribute(attrs, ["displaced_volume", "displaced_volume_m3"])
    mass, msrc = _attribute(attrs, ["displacement_mass", "displacement_mass_kg", "displaced_mass"])
    if mass is not None:
        s.displacement_mass, src = mass, msrc
    elif volume is not None and s.density is not None:
        s.displacement_mass = volume * s.density
    elif radius is not None and s.density is not None:
        s.displacement_mass, src = s.density * 2.0 * math.pi * radius**3 / 3.0, "ρ·2πa³/3"
    else:
        m = re.search(r"displacement ([0-9.eE+-]+) kg", summary)
        if m and _number(m.group(1)):
            s.displacement_mass, src = _number(m.group(1)), "run summary"
    if s.displacement_mass is not None:
        s.notes.append(f"ρ∇ = {s.displacement_mass:.5g} kg ({src})")
    return s

"""Rigid-body degrees of freedom, coefficient names and units as a naval architect reads them.

The Rankine kinds label their dof dimensions with the names of rankine::dof_name (surge, sway,
heave, roll, pitch, yaw); the seakeeping numbering is 1…6 in that order, rotations 4…6. A
coefficient X_ij (added mass, damping, retardation function) takes the units of its base
(translation–translation) value times one metre per rotational index: kg, kg m, kg m² for A_ij.
"""

from __future__ import annotations

import re

DOF_NUMBER = {"surge": 1, "sway": 2, "heave": 3, "roll": 4, "pitch": 5, "yaw": 6}
ROTATIONAL = frozenset({"roll", "pitch", "yaw"})

# Panels of a coefficient matrix, by number of rotational indices.
COUPLING_PANELS = {0: "translational", 1: "coupled translation–rotation", 2: "rotational"}


def is_rotation(dof):
    return str(dof) in ROTATIONAL


def dof_number(dof):
    """Seakeeping number (1…6) of a dof label, or None for an unknown label."""
    return DOF_NUMBER.get(str(dof))


def pair_symbol(letter, dof_i, dof_j):
    """'A35' for (heave, pitch); 'A[heave,foo]' when a label is not a rigid dof."""
    ni, nj = dof_number(dof_i), dof_number(dof_j)
    if ni is None or nj is None:
        return f"{letter}[{dof_i},{dof_j}]"
    return f"{letter}{ni}{nj}"


def pair_label(letter, dof_i, dof_j):
    """Legend text: 'A33 heave', 'A35 heave–pitch'."""
    symbol = pair_symbol(letter, dof_i, dof_j)
    name = str(dof_i) if dof_i == dof_j else f"{dof_i}–{dof_j}"
    return f"{symbol} {name}"


def rotational_power(dof_i, dof_j):
    return int(is_rotation(dof_i)) + int(is_rotation(dof_j))


_TOKEN = re.compile(r"^([A-Za-z]+)(-?\d+)?$")


def multiply_units(units, symbol, exponent):
    """Units times symbol**exponent ('kg s-1' × m → 'kg m s-1', 'N m-1' × m → 'N m m-1': a moment per
    metre of wave amplitude stays readable as such); the input unchanged if unparseable."""
    if exponent == 0:
        return units
    tokens = str(units).split()
    if any(not _TOKEN.match(t) for t in tokens):
        return units
    for k, token in enumerate(tokens):
        m = _TOKEN.match(token)
        if m.group(1) == symbol and int(m.group(2) or 1) > 0:
            total = int(m.group(2) or 1) + exponent
            tokens[k] = symbol if total == 1 else f"{symbol}{total}"
            return " ".join(tokens)
    new = symbol if exponent == 1 else f"{symbol}{exponent}"
    tokens.insert(1 if tokens else 0, new)  # after the leading mass or force symbol: kg m s-1
    return " ".join(tokens)


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def pretty_units(units):
    """'kg m2 s-1' → 'kg·m²/s', 'm m-1' → 'm/m', '1' → '–' (dimensionless): for axis labels."""
    text = str(units).strip()
    if text in ("", "1"):
        return "–"
    tokens = text.split()
    numerator, denominator = [], []
    for token in tokens:
        m = _TOKEN.match(token)
        if not m:
            return text
        symbol, exponent = m.group(1), int(m.group(2) or 1)
        if exponent > 0:
            numerator.append(symbol if exponent == 1 else symbol + str(exponent).translate(_SUPERSCRIPT))
        else:
            e = -exponent
            denominator.append(symbol if e == 1 else symbol + str(e).translate(_SUPERSCRIPT))
    top = "·".join(numerator) if numerator else "1"
    if not denominator:
        return top
    bottom = "·".join(denominator)
    return f"{top}/({bottom})" if len(denominator) > 1 else f"{top}/{bottom}"

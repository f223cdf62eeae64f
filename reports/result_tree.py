# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""Any HDF5 tree as report tables: one per group, its attributes as name/value rows and its datasets
beside them (small ones with their values, large ones by shape and range). The report's inputs
section, and the whole page of a result type it does not know."""
import re

import h5py
import numpy as np

from report_parts import Table, number, text

SMALL = 32  # datasets of at most this many values are shown whole


def slug(path):
    return re.sub(r"[^A-Za-z0-9]+", "-", path).strip("-") or "root"


def value_text(value):
    if isinstance(value, np.ndarray):
        flat = value.ravel()
        if flat.dtype.kind in "OSU":
            return ", ".join(text(v) for v in flat)
        return ", ".join(number(v) for v in flat)
    if isinstance(value, (float, np.floating, int, np.integer)):
        return number(value, 6)
    return text(value)


def dataset_text(d):
    shape = " x ".join(str(n) for n in d.shape) or "scalar"
    if d.size <= SMALL:
        return f"({shape}) {value_text(d[()])}"
    if d.dtype.kind in "iuf":
        values = d[()]
        finite = values[np.isfinite(values)] if d.dtype.kind == "f" else values
        if finite.size:
            return f"({shape}, {d.dtype}) from {number(finite.min())} to {number(finite.max())}"
    return f"({shape}, {d.dtype})"


def group_table(group, id_prefix):
    rows = [[name, value_text(value)] for name, value in group.attrs.items()]
    rows += [[f"{name} (dataset)", dataset_text(d)] for name, d in group.items() if isinstance(d, h5py.Dataset)]
    return Table(f"{id_prefix}-{slug(group.name)}", group.name, ["name", "value"], rows)


def tables(group, id_prefix="tree"):
    """The table of group and of every group below it, depth first."""
    result = [group_table(group, id_prefix)]
    for member in group.values():
        if isinstance(member, h5py.Group):
            result += tables(member, id_prefix)
    return result

# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""The parts of a report page that each result type supplies besides its figures: tables of
estimates (Table), warnings, and the way values are read from HDF5 and written as text."""
import math
from typing import NamedTuple

import numpy as np


class Table(NamedTuple):
    """A table of the page: id (unique in the page, for links and tests), caption, header, rows of cells."""
    id: str
    caption: str
    header: list
    rows: list


def text(value):
    """An HDF5 string (bytes, numpy bytes or str) as str; an array of them as a list of str."""
    if isinstance(value, (bytes, np.bytes_)):
        return value.decode("utf-8", "replace")
    if isinstance(value, np.ndarray) and value.dtype.kind in "OSU":
        return [text(v) for v in value.ravel()]
    return str(value)


def strings(dataset):
    """A 1-D string dataset as a list of str."""
    return [text(v) for v in dataset[()]]


def number(x, digits=4):
    """A number as the report writes it: 4 significant digits, NaN as a dash."""
    if isinstance(x, (bytes, str, np.bytes_)):
        return text(x)
    x = float(x)
    if math.isnan(x):
        return "–"
    return f"{x:.{digits}g}"


def interval(lower, upper):
    """A 95 % interval as [lower, upper], a dash when either end is missing."""
    if not (np.isfinite(float(lower)) and np.isfinite(float(upper))):
        return "–"
    return f"[{number(lower)}, {number(upper)}]"


def chi2_quality(chi2, nu, p):
    """χ² with its degrees of freedom, χ²/ν and p, as a page's headline says it."""
    if nu <= 0:
        return f"chi2 = {number(chi2)} with no degrees of freedom left: the fit's quality cannot be tested"
    return f"chi2 = {number(chi2)} on {nu} degrees of freedom: chi2/nu = {number(chi2 / nu, 3)}, p = {number(p, 3)}"


def lines(value):
    """The non-empty lines of a newline-separated string attribute (warnings, findings, notes)."""
    return [line for line in text(value).splitlines() if line.strip()]

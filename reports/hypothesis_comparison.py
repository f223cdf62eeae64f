#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""The report of `jointcal compare`: the hypotheses ranked (chi2, degrees of freedom, p, AICc, its
difference from the best, the Akaike weight, BIC, the map RMS of both groups, the predicted GSK101
lateral area and the free parameters), the nested tests, the gap between the measured mean maps'
metrics and the limbs' means, and the figure: the predicted maps of the best three hypotheses
(each read from its own fit result, OUTPUT-STEM.NAME.h5 beside the comparison) beside the
measured mean maps.
Usage: hypothesis_comparison.py RESULT.h5 OUT.png"""
import os

import matplotlib.pyplot as plt
import numpy as np

import figure_file
import h5py
from report_parts import Table, chi2_quality, number, strings, text
from surface_map import draw_map

RESULT_TYPE = "compare"


def recognises(f):
    return text(f.attrs.get("command", "")) == "compare" and "hypotheses" in f


def ranking(f):
    return strings(f["ranking"])


def fit_file(f, name):
    """The fit result of hypothesis `name`, beside the comparison."""
    return os.path.splitext(f.filename)[0] + "." + name + ".h5"


def tables(f):
    h = f["hypotheses"]
    rows = []
    for name in ranking(f):
        a = h[name].attrs
        free = h[name]["free_parameters"]
        values = ", ".join(f"{p} = {number(free[p].attrs['value'])} {text(free[p].attrs['unit'])}" for p in free)
        rms = h[name]["map_rms"].attrs
        rows.append([name, str(len(free)), number(a["chi2"]), str(a["dof"]), number(a["p_value"], 3),
                     number(a["aicc"]), number(a["delta"], 3), number(a["weight"], 3), number(a["bic"]),
                     number(rms.get("control", np.nan)), number(rms.get("gsk101", np.nan)),
                     number(a["gsk101_lateral_area"]), values])
    out = [Table("ranking", f"Hypotheses ranked by {text(f.attrs['criterion'])} ({f.attrs['observations']} observations; "
                            f"chi2 {text(f.attrs['chi2_weights'])})",
                 ["hypothesis", "k", "chi2", "dof", "p", "AICc", "delta", "weight", "BIC", "map RMS control [R]",
                  "map RMS GSK101 [R]", "GSK101 lateral area [R^2]", "free parameters"], rows)]
    nested = [[name, number(t.attrs["delta_chi2"]), number(t.attrs["likelihood_ratio_p"], 3),
               "yes" if t.attrs["boundary_mixture"] else "no", number(t.attrs["scaled_f_p"], 3), text(t.attrs["reading"])]
              for name, t in f["nested"].items()] if "nested" in f else []
    if nested:
        out.append(Table("nested", "Nested pairs: the tests of the added parameters",
                         ["null within alternative", "delta chi2", "LR p", "boundary mixture", "scaled F p", "reading"],
                         nested))
    if "mean_map_gap" in f:
        gap = [[group, metric, number(m.attrs["mean_map"]), number(m.attrs["limbs_mean"]), number(m.attrs["limbs_se"])]
               for group, g in f["mean_map_gap"].items() for metric, m in g.items()]
        out.append(Table("mean-map-gap", "The measured mean maps' metrics against the limbs' means (a mean map is not "
                                         "the map of a mean limb)", ["group", "metric", "mean map", "limbs' mean", "SE"],
                         gap))
    return out


def figures(f):
    best = [name for name in ranking(f)[:3] if os.path.isfile(fit_file(f, name))]
    if not best:
        return []
    measured = None
    fig = plt.figure(figsize=(10, 4.2 * (len(best) + 1)))
    rows = len(best) + 1
    im = None
    for k, name in enumerate(best):
        with h5py.File(fit_file(f, name), "r") as fit:
            for j, group in enumerate(("control", "gsk101")):
                im = draw_map(fig.add_subplot(rows, 2, 2 * k + j + 1), fit["predicted_maps"][group][()],
                              f"{k + 1}. {name}: predicted {group}")
            if measured is None and "measured_maps" in fit:
                measured = {g: fit["measured_maps"][g][()] for g in ("control", "gsk101")}
    if measured is not None:
        for j, group in enumerate(("control", "gsk101")):
            draw_map(fig.add_subplot(rows, 2, 2 * len(best) + j + 1), measured[group], f"measured mean {group}")
    fig.colorbar(im, ax=fig.axes, label="h", shrink=0.5)
    return [("The predicted maps of the best three hypotheses, and the measured mean maps", fig)]


def headline(f):
    """The best hypothesis, its weight and quality, and whether even it fails the data."""
    best = ranking(f)[0]
    a = f["hypotheses"][best].attrs
    chi2, nu, p = float(a["chi2"]), int(a["dof"]), float(a["p_value"])
    out = [f"{best} ranks first by {text(f.attrs['criterion'])} (Akaike weight {number(a['weight'], 3)}): "
           + chi2_quality(chi2, nu, p)]
    if nu > 0 and p < 0.05:
        out.append(f"Even {best} leaves residuals beyond the measured means' errors: the ranking says which hypothesis "
                   "the data prefer, not that it fits.")
    return out


def warnings(f):
    found = [f"{name}: {text(t.attrs['reading'])}" for name, t in f["nested"].items()] if "nested" in f else []
    missing = [name for name in ranking(f)[:3] if not os.path.isfile(fit_file(f, name))]
    if missing:
        found.append("no fit result beside the comparison for " + ", ".join(missing) + ": their maps are not drawn")
    return found


if __name__ == "__main__":
    figure_file.main(figures, __doc__)

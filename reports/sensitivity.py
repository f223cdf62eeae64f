#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""The report of `jointcal sensitivity` (layout in data/README.md): the figures its method gives,
each drawn only when the result holds it (tornado of the local elasticities, the Fisher
correlations, OAT curves, the Morris mu*-sigma plane with 95 % intervals, Sobol S1 and ST with 95 %
intervals and their convergence at N/4, N/2, N, the indices of functional outputs over time), the
run, the parameter ranges, the indices of every observable and what the data cannot determine.
Usage: sensitivity.py RESULT.h5 OUT.png"""
import math

import matplotlib.pyplot as plt
import numpy as np

import figure_file
from report_parts import Table, interval, number, strings, text

RESULT_TYPE = "sensitivity"
INDEX_NAMES = {"first_order": "S1", "total": "ST", "mu_star": "mu*", "mu": "mu", "sigma": "sigma",
               "elasticity": "elasticity"}


def recognises(f):
    return text(f.attrs.get("result_type", "")) == RESULT_TYPE


def parameters(f):
    return strings(f["parameters/names"])


def observables(f):
    return strings(f["observables/names"])


def index(f, observable, parameter, kind):
    """(value, lower95, upper95) of an index, or None when the result does not have it."""
    path = f"indices/{observable}/{parameter}/{kind}"
    if path not in f:
        return None
    a = f[path].attrs
    return a["value"], a.get("lower95", np.nan), a.get("upper95", np.nan)


def indices(f, observable, kind):
    """Values and their lower and upper 95 % error-bar lengths over the parameters (NaN where absent)."""
    rows = [index(f, observable, p, kind) or (np.nan, np.nan, np.nan) for p in parameters(f)]
    value, lower, upper = (np.array(c, dtype=float) for c in zip(*rows))
    return value, np.nan_to_num(np.abs(value - lower)), np.nan_to_num(np.abs(upper - value))


def having(f, kind):
    return [o for o in observables(f) if any(index(f, o, p, kind) for p in parameters(f))]


def panels(n, width=5.0, height=4.0, columns=3):
    """A figure of n panels, up to `columns` in a row; the unused axes removed."""
    cols = min(n, columns)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(width * cols, height * rows), squeeze=False)
    axes = axes.ravel()
    for ax in axes[n:]:
        ax.remove()
    return fig, axes[:n]


def tornado(f):
    chosen = having(f, "elasticity")
    if not chosen:
        return []
    names = np.array(parameters(f))
    fig, axes = panels(len(chosen), height=0.5 * len(names) + 1.5)
    for ax, o in zip(axes, chosen):
        value, lower, upper = indices(f, o, "elasticity")
        order = np.argsort(np.abs(np.nan_to_num(value)))
        y = np.arange(len(order))
        ax.barh(y, value[order], xerr=[lower[order], upper[order]], color=np.where(value[order] >= 0, "C0", "C3"))
        ax.set_yticks(y, names[order])
        ax.axvline(0, color="k", lw=0.8)
        ax.set(title=o, xlabel="elasticity d ln y / d ln theta")
    fig.tight_layout()
    return [("Local elasticities at the nominal point (tornado; 95 % intervals)", fig)]


def fisher(f):
    if "fisher" not in f:
        return []
    g = f["fisher"]
    names = strings(g["parameters"])
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    im = ax[0].imshow(g["correlation"][()], cmap="RdBu_r", vmin=-1, vmax=1)
    ax[0].set_xticks(range(len(names)), names, rotation=45)
    ax[0].set_yticks(range(len(names)), names)
    fig.colorbar(im, ax=ax[0], label="correlation")
    ax[0].set_title(f"correlations of the estimates at {100 * g.attrs['noise_relative']:.3g} % noise")
    ax[1].semilogy(np.sort(np.abs(g["eigenvalues"][()]))[::-1], "o-")
    ax[1].set(xlabel="eigen-direction (strongest first)", ylabel="eigenvalue of the Fisher information",
              title="what the data determine")
    fig.tight_layout()
    return [("Fisher information: correlations and eigenvalues", fig)]


def oat(f):
    if "oat" not in f:
        return []
    names = parameters(f)
    p = f["parameters"]
    lower, upper, scale = p["lower"][()], p["upper"][()], strings(p["scale"])
    chosen = observables(f)
    fig, axes = panels(len(chosen))
    for ax, o in zip(axes, chosen):
        for k, name in enumerate(names):
            if f"oat/{name}/{o}" not in f:
                continue
            x = f[f"oat/{name}/values"][()]
            if scale[k] == "log":
                position = np.log(x / lower[k]) / np.log(upper[k] / lower[k])
            else:
                position = (x - lower[k]) / (upper[k] - lower[k])
            ax.plot(position, f[f"oat/{name}/{o}"][()], "o-", ms=3, label=name)
        ax.set(title=o, xlabel="position in the parameter's range (log where the range is)")
        ax.legend(fontsize=7)
    fig.tight_layout()
    return [("One-at-a-time sweeps across each range, the others at their nominal values", fig)]


def morris(f):
    chosen = having(f, "mu_star")
    if not chosen:
        return []
    names = parameters(f)
    fig, axes = panels(len(chosen), width=5.5, height=4.5)
    for ax, o in zip(axes, chosen):
        m, m_lower, m_upper = indices(f, o, "mu_star")
        s, s_lower, s_upper = indices(f, o, "sigma")
        ax.errorbar(m, s, xerr=[m_lower, m_upper], yerr=[s_lower, s_upper], fmt="o", capsize=3)
        for name, x, y in zip(names, m, s):
            ax.annotate(f" {name}", (x, y), fontsize=8)
        top = np.nanmax(np.concatenate([m + m_upper, s + s_upper, [0]]))
        ax.plot([0, top], [0, top], "--", color="grey", lw=0.8, label="sigma = mu*")
        ax.set(title=o, xlabel="mu* (mean |elementary effect|)", ylabel="sigma (spread of the effects)")
        ax.legend(fontsize=7)
    fig.tight_layout()
    return [("Morris screening: the mu*-sigma plane with 95 % bootstrap intervals", fig)]


def sobol(f):
    chosen = having(f, "total")
    if not chosen:
        return []
    names = parameters(f)
    x = np.arange(len(names))
    fig, axes = panels(len(chosen), width=max(5, 0.6 * len(names) + 2))
    for ax, o in zip(axes, chosen):
        for shift, kind, colour in ((-0.2, "first_order", "C0"), (0.2, "total", "C1")):
            value, lower, upper = indices(f, o, kind)
            ax.bar(x + shift, value, 0.4, yerr=[lower, upper], capsize=3, color=colour, label=INDEX_NAMES[kind])
        ax.set_xticks(x, names, rotation=45 if len(names) > 5 else 0)
        ax.set(title=o, ylabel="Sobol index")
        ax.legend(fontsize=7)
    fig.tight_layout()
    return [("Sobol indices: first order (S1) and total (ST) with 95 % bootstrap intervals", fig)]


def convergence(f):
    if "convergence" not in f:
        return []
    samples = f["convergence/samples"][()]
    chosen = [o for o in observables(f) if o in f["convergence"]]
    fig, axes = panels(len(chosen))
    for ax, o in zip(axes, chosen):
        for k, name in enumerate(parameters(f)):
            for kind, style in (("total", "-"), ("first_order", "--")):
                path = f"convergence/{o}/{name}/{kind}"
                if path not in f:
                    continue
                g = f[path]
                ax.plot(samples, g["value"][()], style + "o", ms=3, color=f"C{k}",
                        label=f"{name} {INDEX_NAMES[kind]}")
                ax.fill_between(samples, g["lower95"][()], g["upper95"][()], color=f"C{k}", alpha=0.12)
        ax.set_xscale("log", base=2)
        ax.set(title=o, xlabel="samples N", ylabel="index (95 % interval shaded)")
        ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    return [("Convergence of the Sobol indices at N/4, N/2 and N", fig)]


def functional(f):
    if "functional" not in f:
        return []
    names = parameters(f)
    plots = [(o, kind) for o, g in f["functional"].items() for kind in INDEX_NAMES if kind in g]
    if not plots:
        return []
    fig, axes = panels(len(plots))
    for ax, (o, kind) in zip(axes, plots):
        g = f["functional"][o]
        values = g[kind][()]
        for k, name in enumerate(names):
            ax.plot(g["times_s"][()], values[:, k], label=name)
        ax.set(title=f"{o}: {INDEX_NAMES[kind]}", xlabel="time [s]")
        ax.legend(fontsize=7)
    fig.tight_layout()
    return [("Indices of the functional outputs over time", fig)]


def figures(f):
    return tornado(f) + fisher(f) + oat(f) + morris(f) + sobol(f) + convergence(f) + functional(f)


def tables(f):
    a = dict(f.attrs)
    if "cost" in f:  # the evaluations' count and cost (resumed, failed, ranks, threads, seconds)
        a.update({k: v for k, v in f["cost"].attrs.items() if k != "plan"})
    run = [[k, number(a[k]) if k in a else "–"] for k in ("scene", "method", "level", "samples", "trajectories", "seed",
                                                          "evaluations", "resumed", "failed", "ranks",
                                                          "threads_per_rank", "seconds")]
    p = f["parameters"]
    ranges = [[name, number(lo), number(hi), number(nominal), s, u, r] for name, lo, hi, nominal, s, u, r in
              zip(parameters(f), p["lower"][()], p["upper"][()], p["nominal"][()], strings(p["scale"]),
                  strings(p["unit"]), strings(p["reason"]))]
    result = [Table("run", "Analysis", ["", ""], run),
              Table("parameters", "Parameter ranges", ["parameter", "lower", "upper", "nominal", "scale", "unit",
                                                       "reason"], ranges)]
    units = dict(zip(observables(f), strings(f["observables/unit"])))
    for o in observables(f):
        kinds = [k for k in INDEX_NAMES if any(index(f, o, name, k) for name in parameters(f))]
        rows = []
        for name in parameters(f):
            cells = [index(f, o, name, k) for k in kinds]
            rows.append([name] + [f"{number(c[0], 3)} {interval(c[1], c[2])}" if c else "–" for c in cells])
        result.append(Table(f"indices-{o}", f"Indices of {o} [{units.get(o, '')}] (value [95 % interval])",
                            ["parameter"] + [INDEX_NAMES[k] for k in kinds], rows))
    if "fisher" in f:
        g = f["fisher"]
        names = strings(g["parameters"])
        half = g["half_width95_decades"][()] if "half_width95_decades" in g else [np.nan] * len(names)
        rows = [[n, "yes" if d else "no", number(h, 3)] for n, d, h in zip(names, g["determined"][()], half)]
        for key, label in (("combinations", "determined combination"),
                           ("undetermined_combinations", "undetermined combination"),
                           ("unidentifiable", "practically unidentifiable")):
            rows += [[label, c, ""] for c in (strings(g[key]) if key in g else [])]
        result.append(Table("fisher", f"Identifiability at {100 * g.attrs['noise_relative']:.3g} % noise "
                                      "(Fisher information)", ["parameter", "determined", "95 % half-width [decades]"],
                            rows))
    return result


def warnings(f):
    return strings(f["warnings"]) if "warnings" in f else []


if __name__ == "__main__":
    figure_file.main(figures, __doc__)

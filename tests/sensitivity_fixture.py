#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""Synthetic `jointcal sensitivity` results in the layout of data/README.md, one per method, for the
report's tests: DIR/sensitivity-local.h5 (the indentation scene, with a functional output and the
Fisher information), -oat.h5 (indentation), -morris.h5 and -sobol.h5 (Ishigami, its exact indices
with bootstrap-like intervals and their convergence). The tree is written as the command writes
its JSON: object -> group, number/string/bool -> attribute, numbers -> 1-D dataset, equal-length
rows of numbers -> 2-D dataset, strings -> UTF-8 string dataset, None -> NaN.
Usage: sensitivity_fixture.py DIR"""
import os
import sys

import h5py
import numpy as np

INDENTATION = {"names": ["K0", "mu", "lambda", "radius"], "lower": [1e-4, 50, 50, 10], "upper": [1e-2, 200, 200, 50],
               "nominal": [1e-3, 100, 100, 25], "scale": ["log", "log", "log", "linear"],
               "unit": ["um^2", "kPa", "kPa", "um"],
               "reason": ["gels to cartilage", "measured gel range", "measured gel range", "indenters in use"]}
INDENTATION_OBSERVABLES = {"names": ["peak_force_uN", "relaxed_fraction", "half_relaxation_s"],
                           "unit": ["uN", "1", "s"]}
ISHIGAMI = {"names": ["x1", "x2", "x3"], "lower": [-np.pi] * 3, "upper": [np.pi] * 3, "nominal": [0.0] * 3,
            "scale": ["linear"] * 3, "unit": ["1"] * 3, "reason": ["the Ishigami function's range"] * 3}
S1, ST = [0.3139, 0.4424, 0.0], [0.5576, 0.4424, 0.2437]


def write(node, value, name):
    """One member of the JSON tree under node, by the generic mapping."""
    if isinstance(value, dict):
        group = node.create_group(name)
        for key, member in value.items():
            write(group, member, key)
    elif value is None:
        node.attrs[name] = np.nan
    elif isinstance(value, (bool, int, float, str)):
        node.attrs[name] = value
    elif all(isinstance(v, str) for v in value):
        node.create_dataset(name, data=value, dtype=h5py.string_dtype("utf-8"))
    else:
        node.create_dataset(name, data=np.array(value, dtype=float))


def interval(value, half):
    return {"value": value, "lower95": value - half, "upper95": value + half}


def run(scene, method, parameters, observables, **members):
    tree = {"result_type": "sensitivity", "scene": scene, "method": method, "level": "closed-form", "samples": 1024,
            "trajectories": 20, "seed": 7, "evaluations": 5120, "failed": 0, "ranks": 1, "seconds": 1.5,
            "version": "fixture", "command_line": f"jointcal sensitivity {scene} --method {method} --seed 7",
            "inputs": {"parameters_file": f"configs/sensitivity-{scene}.csv", "parameters_fnv1a64": "0123456789abcdef"},
            "parameters": parameters, "observables": observables, "warnings": []}
    tree.update(members)
    return tree


def local():
    e = {"peak_force_uN": [0.05, 0.95, 0.02, 1.5], "relaxed_fraction": [0.4, -0.2, -0.3, -0.6],
         "half_relaxation_s": [-0.98, -0.5, -0.4, 1.9]}
    names = INDENTATION["names"]
    indices = {o: {p: {"elasticity": interval(v, 0.01)} for p, v in zip(names, values)} for o, values in e.items()}
    t = np.linspace(0, 200, 25)
    curve = np.outer(np.exp(-t / 60), [0.3, -0.1, -0.2, 0.05])
    correlation = np.eye(4)
    correlation[1, 2] = correlation[2, 1] = -0.97
    w, v = np.linalg.eigh(correlation)
    return run("indentation", "local", INDENTATION, INDENTATION_OBSERVABLES, indices=indices,
               functional={"normalised_curve": {"times_s": list(t), "elasticity": curve.tolist()}},
               fisher={"noise_relative": 0.002, "parameters": names, "correlation": correlation.tolist(),
                       "eigenvalues": list(w), "eigenvectors": v.tolist(), "determined": [1, 0, 0, 1],
                       "combinations": ["log10 K0 - 0.1 log10 radius", "log10 mu + log10 lambda"],
                       "unidentifiable": ["mu", "lambda"]},
               warnings=["mu and lambda are practically unidentifiable at 0.2 % noise (correlation -0.97)"])


def oat():
    p = INDENTATION
    sweeps = {}
    for k, name in enumerate(p["names"]):
        values = np.geomspace(p["lower"][k], p["upper"][k], 9) if p["scale"][k] == "log" \
            else np.linspace(p["lower"][k], p["upper"][k], 9)
        x = np.linspace(-1, 1, 9)
        sweeps[name] = {"values": list(values), "peak_force_uN": list(30 + (k + 1) * 3 * x),
                        "relaxed_fraction": list(0.13 + 0.02 * k * x), "half_relaxation_s": list(40 * np.exp(x * k / 2))}
    return run("indentation", "oat", p, INDENTATION_OBSERVABLES, oat=sweeps)


def morris():
    mu_star, sigma = [7.6, 7.9, 6.0], [7.0, 0.5, 8.2]
    indices = {"y": {p: {"mu_star": interval(m, 0.8), "mu": interval(0.5 * m, 1.5), "sigma": interval(s, 1.0)}
                     for p, m, s in zip(ISHIGAMI["names"], mu_star, sigma)}}
    return run("ishigami", "morris", ISHIGAMI, {"names": ["y"], "unit": ["1"]}, indices=indices)


def sobol():
    names = ISHIGAMI["names"]
    indices = {"y": {p: {"first_order": interval(a, 0.03), "total": interval(b, 0.03)} for p, a, b in zip(names, S1, ST)}}
    half = [0.12, 0.06, 0.03]
    convergence = {"samples": [256, 512, 1024],
                   "y": {p: {"first_order": {"value": [a + h / 2 for h in half], "lower95": [a - h / 2 for h in half],
                                             "upper95": [a + h for h in half]},
                             "total": {"value": [b - h / 3 for h in half], "lower95": [b - h for h in half],
                                       "upper95": [b + h / 2 for h in half]}}
                         for p, a, b in zip(names, S1, ST)}}
    return run("ishigami", "sobol", ISHIGAMI, {"names": ["y"], "unit": ["1"]}, indices=indices,
               convergence=convergence,
               warnings=["x3 has a first-order index of 0 within its interval: it acts only through interactions"])


def evaluations(f, parameters, observables):
    """The HDF5-only group beside the root attribute of the same name: every evaluated point and output."""
    points = np.random.default_rng(3).uniform(0, 1, (64, len(parameters["names"])))
    g = f.create_group("evaluations")
    g.create_dataset("points", data=points)
    g.create_dataset("outputs", data=np.outer(points.sum(axis=1), np.ones(len(observables["names"]))))


def main(directory):
    os.makedirs(directory, exist_ok=True)
    for method, tree in (("local", local()), ("oat", oat()), ("morris", morris()), ("sobol", sobol())):
        with h5py.File(os.path.join(directory, f"sensitivity-{method}.h5"), "w") as f:
            for key, member in tree.items():
                write(f, member, key)
            evaluations(f, tree["parameters"], tree["observables"])


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])

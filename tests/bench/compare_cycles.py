#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""Difference of two `forward humerus` results (benchmark helper, not a test).

Usage: compare_cycles.py OLD.h5 NEW.h5

Prints the largest difference of the end-of-cycle surface displacement relative to the largest
|u| of the old result, and the largest differences of ϑ and of ∫⟨p⟩dt relative to their largest
values, with each run's statistics (seconds, Newton iterations, factorisations).
"""
import sys

import h5py
import numpy as np


def fields(name):
    with h5py.File(name, "r") as f:
        u = f["surface/displacement_um"][()].reshape(-1, 3)
        stats = {k: f["statistics"].attrs[k] for k in f["statistics"].attrs}
        return u, f["growth/theta"][()], f["growth/stimulus_integral_kPa_s"][()], stats


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: compare_cycles.py OLD.h5 NEW.h5")
    u0, t0, s0, st0 = fields(sys.argv[1])
    u1, t1, s1, st1 = fields(sys.argv[2])
    largest = np.max(np.linalg.norm(u0, axis=1))
    du = np.max(np.linalg.norm(u1 - u0, axis=1)) / largest
    dt = np.max(np.abs(t1 - t0)) / max(np.max(np.abs(t0 - 1)), 1e-300)
    ds = np.max(np.abs(s1 - s0)) / max(np.max(np.abs(s0)), 1e-300)
    for label, st in (("old", st0), ("new", st1)):
        print(f"{label}: {st['seconds']:.1f} s, {int(st['newton_iterations'])} Newton iterations, "
              f"{int(st['factorisations'])} factorisations")
    print(f"speed-up {st0['seconds'] / st1['seconds']:.2f}")
    print(f"end-of-cycle surface |u| difference / largest |u| ({largest:.4g} um): {du:.2e}")
    print(f"theta - 1 difference / largest theta - 1: {dt:.2e}")
    print(f"integral of <p> dt difference / its largest value: {ds:.2e}")


if __name__ == "__main__":
    main()

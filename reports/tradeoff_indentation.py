#!/usr/bin/env python3
"""Figure of `jointcal tradeoff indentation`: the curve at every level, the error of each against
the reference over time, and error against cost.  Usage: tradeoff_indentation.py RESULT.h5 OUT.png"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main(result, figure):
    with h5py.File(result, "r") as f:
        t = f["time_s"][()]
        levels = sorted(f["levels"].items(), key=lambda kv: kv[1].attrs["order"])
        curves = [(name, g["force_nN"][()], dict(g.attrs)) for name, g in levels]
    ref = curves[-1][1]
    peak = np.argmax(ref)
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    for name, force, attrs in curves:
        ax[0].plot(t, force / force[peak], label=name)
        if name != curves[-1][0]:
            g, g_ref = force / force[peak], ref / ref[peak]
            ax[1].plot(t, 100 * (g * np.dot(g, g_ref) / np.dot(g, g) - g_ref), label=name)
            ax[2].loglog(attrs["seconds"], 100 * attrs["shape_error"], "o")
            ax[2].annotate(f" {name}\n bias {attrs['log10_K0_bias']:+.3f}", (attrs["seconds"], 100 * attrs["shape_error"]))
    ax[0].set(xlabel="time from contact [s]", ylabel="force / peak force [-]", title="curves")
    ax[1].set(xlabel="time from contact [s]", ylabel="shape error after the peak factor [% of peak]", title=f"against {curves[-1][0]}")
    ax[2].set(xlabel="wall time per curve [s]", ylabel="largest shape error [% of peak]",
              title="cost and accuracy (bias in log10 K0)")
    for a in ax[:2]:
        a.legend(fontsize=8)
        a.grid(alpha=0.3)
    ax[2].grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(figure, dpi=120)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])

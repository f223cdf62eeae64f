# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""What the figure scripts share: every script's figures(RESULT) returns a list of (caption,
matplotlib figure); its command line `SCRIPT RESULT.h5 FIGURE.png` writes them as one PNG (several
stacked top to bottom) and the HTML report embeds each as PNG bytes."""
import io
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

DPI = 110


def png(figure, dpi=DPI):
    """The figure as PNG bytes; the figure is closed."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=dpi)
    plt.close(figure)
    return buffer.getvalue()


def pixels(figure, dpi):
    figure.set_dpi(dpi)
    figure.canvas.draw()
    rgba = np.asarray(figure.canvas.buffer_rgba())[..., :3].copy()
    plt.close(figure)
    return rgba


def save(figures, path, dpi=DPI):
    """One figure as it is; several stacked top to bottom on white, left-aligned."""
    if len(figures) == 1:
        figures[0].savefig(path, dpi=dpi)
        plt.close(figures[0])
        return
    images = [pixels(f, dpi) for f in figures]
    width = max(i.shape[1] for i in images)
    padded = [np.pad(i, ((0, 0), (0, width - i.shape[1]), (0, 0)), constant_values=255) for i in images]
    plt.imsave(path, np.concatenate(padded))


def main(figures, usage):
    """The command line of a figure script whose figures(f) takes the open result file."""
    if len(sys.argv) != 3:
        sys.exit(usage)
    with h5py.File(sys.argv[1], "r") as f:
        drawn = [figure for _, figure in figures(f)]
    if not drawn:
        sys.exit(f"{sys.argv[1]}: nothing to draw")
    save(drawn, sys.argv[2])

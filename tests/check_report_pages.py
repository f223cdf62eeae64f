#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""Loads report pages in headless Chromium and checks them: every image is embedded (a data URI)
and decodes (naturalWidth > 0, recorded into the DOM by an injected script and read back with
--dump-dom), the expected tables are present, and a screenshot is not one colour. Exit status 1
with a line per failure.
Usage: check_report_pages.py CHROMIUM WORKDIR PAGE.html:MIN_IMAGES:TABLE_ID,TABLE_ID... ..."""
import os
import re
import subprocess
import sys

import matplotlib.image
import numpy as np

CHECK = """<script>
window.addEventListener("load", function () {
  var images = Array.from(document.images);
  var broken = images.filter(function (i) { return !(i.complete && i.naturalWidth > 0); });
  var r = document.createElement("div");
  r.id = "report-check";
  r.setAttribute("data-images", images.length);
  r.setAttribute("data-broken", broken.length);
  r.setAttribute("data-tables", Array.from(document.querySelectorAll("table")).map(function (t) { return t.id; }).join(" "));
  document.body.appendChild(r);
});
</script>"""


def chromium(binary, workdir, *arguments):
    command = [binary, "--headless", "--no-sandbox", "--disable-gpu", f"--user-data-dir={workdir}/chromium-profile",
               *arguments]
    return subprocess.run(command, capture_output=True, text=True, timeout=120).stdout


def loaded(binary, workdir, page):
    """(images, broken images, table ids) as the page's injected check recorded them (None if the
    page did not load), and what is wrong with its screenshot (None: nothing); one Chromium run."""
    with open(page, encoding="utf-8") as stream:
        content = stream.read()
    probe = os.path.join(workdir, "probe-" + os.path.basename(page))
    with open(probe, "w", encoding="utf-8") as stream:
        stream.write(content.replace("</body>", CHECK + "</body>"))
    shot = probe + ".png"
    dom = chromium(binary, workdir, "--virtual-time-budget=20000", "--window-size=1280,1600", f"--screenshot={shot}",
                   "--dump-dom", "file://" + os.path.abspath(probe))
    m = re.search(r'<div id="report-check" data-images="(\d+)" data-broken="(\d+)" data-tables="([^"]*)">', dom)
    record = (int(m.group(1)), int(m.group(2)), set(m.group(3).split())) if m else None
    return record, blank(shot)


def blank(shot):
    if not os.path.isfile(shot):
        return "no screenshot"
    pixels = matplotlib.image.imread(shot)[..., :3].reshape(-1, 3)
    colours = len(np.unique(np.round(pixels * 255).astype(int), axis=0))
    return f"the screenshot has {colours} colour(s)" if colours < 16 else None


def check(binary, workdir, spec):
    page, minimum, tables = spec.split(":")
    with open(page, encoding="utf-8") as stream:
        content = stream.read()
    failures = []
    sources = re.findall(r'<img [^>]*src="([^"]*)"', content)
    failures += [f"image not embedded: {s[:60]}" for s in sources if not s.startswith("data:image/png;base64,")]
    result, problem = loaded(binary, workdir, page)
    if problem:
        failures.append(problem)
    if result is None:
        return failures + ["the page did not load (no check in the dumped DOM)"]
    images, broken, found = result
    if images < int(minimum):
        failures.append(f"{images} images, expected at least {minimum}")
    if broken:
        failures.append(f"{broken} of {images} images do not decode")
    missing = [t for t in tables.split(",") if t and t not in found]
    if missing:
        failures.append(f"tables missing: {', '.join(missing)} (present: {' '.join(sorted(found))})")
    return failures


def main(binary, workdir, specs):
    failed = False
    for spec in specs:
        for failure in check(binary, workdir, spec):
            print(f"{spec.split(':')[0]}: {failure}")
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2], sys.argv[3:]))

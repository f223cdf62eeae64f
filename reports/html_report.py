#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
"""The self-contained HTML page of a jointcal result file, drawn from the file alone: a header
(result type, date, command line, version), the estimates, the warnings, the figures (embedded
PNG), the inputs with their hashes and everything else in the file. The result type comes from
the file's result_type attribute (or its layout); a file of another type gets its whole tree.
Usage: html_report.py RESULT.h5 OUT.html
       html_report.py --index INDEX.html RESULT.h5...   (each result's page beside it, RESULT.html,
                                                         and an index page linking them)"""
import base64
import datetime
import html
import os
import sys
import warnings
from typing import NamedTuple

import h5py

import figure_file
import forward_humerus
import forward_indentation
import forward_verification
import growth_fit
import hypothesis_comparison
import permeability_each
import permeability_fit
import result_tree
import sensitivity
import surface_map
import tradeoff_humerus
import tradeoff_indentation
from report_parts import text

RESULT_TYPES = (sensitivity, permeability_fit, permeability_each, growth_fit, hypothesis_comparison, tradeoff_indentation, tradeoff_humerus, surface_map,
                forward_verification, forward_humerus, forward_indentation)
STYLE = """body{font-family:sans-serif;margin:1.5em auto;max-width:1250px;padding:0 1em;color:#222}
h1{font-size:1.5em}h2{font-size:1.2em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:1.6em}
table{border-collapse:collapse;margin:.6em 0 1.2em;font-size:.9em;min-width:28em}caption{text-align:left;font-weight:bold;padding:.3em 0}
td,th{border:1px solid #ccc;padding:.25em .5em;vertical-align:top;white-space:pre-wrap;text-align:left}
th{background:#f2f2f2}img{max-width:100%;border:1px solid #eee}figure{margin:1em 0}
figcaption{font-size:.9em;color:#555}.warnings li{color:#8a4b00}code{background:#f4f4f4;padding:.1em .3em}
.headline{font-weight:bold}.warning-count{color:#8a4b00}.thumbnails img{margin:0 .5em .5em 0;vertical-align:top}
section.result{border-top:2px solid #ccc;margin-top:1.5em}"""


class ReportError(Exception):
    """A result the report cannot read; its message names the file."""


def open_result(path):
    if not os.path.isfile(path):
        raise ReportError(f"{path}: no such file")
    if not h5py.is_hdf5(path):
        raise ReportError(f"{path}: not an HDF5 file (jointcal results are HDF5, layouts in data/README.md)")
    return h5py.File(path, "r")


def result_type(f):
    """The module that reports on f, or None."""
    declared = text(f.attrs.get("result_type", ""))
    for module in RESULT_TYPES:
        if module.RESULT_TYPE == declared:
            return module
    for module in RESULT_TYPES:
        if not declared and module.recognises(f):
            return module
    return None


def run_record(path, f):
    """Type, date, command line and version of the run, from the root (older files: inputs, mtime)."""
    inputs = f["inputs"].attrs if "inputs" in f else {}
    module = result_type(f)
    date = text(f.attrs["date"]) if "date" in f.attrs else datetime.datetime.fromtimestamp(
        os.path.getmtime(path), datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ") + " (the file's modification)"
    command = f.attrs.get("command_line", inputs.get("command_line", "(not recorded)"))
    return {"result file": os.path.basename(path), "result type": module.RESULT_TYPE if module else "(unknown)",
            "date": date, "command line": text(command), "version": text(f.attrs.get("version", "(not recorded)"))}


def table_html(t):
    head = "".join(f"<th>{html.escape(str(h))}</th>" for h in t.header) if any(t.header) else ""
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in row) + "</tr>" for row in t.rows)
    return (f'<table id="{html.escape(t.id)}"><caption>{html.escape(t.caption)}</caption>'
            + (f"<thead><tr>{head}</tr></thead>" if head else "") + f"<tbody>{body}</tbody></table>")


def image_html(caption, data, width=None):
    size = f' width="{width}"' if width else ""
    return f'<img alt="{html.escape(caption)}"{size} src="data:image/png;base64,{base64.b64encode(data).decode("ascii")}">'


class Drawn(NamedTuple):
    """What a result's page shows, drawn once for its page and the index."""
    record: dict
    tables: list      # the type's tables (Table)
    figures: list     # (caption, PNG bytes)
    warnings: list
    headline: list    # sentences: what the result says, and what a poor fit means where there is one
    drawn: bool       # False: no page for the type, or it could not be drawn
    inputs: list
    everything: list


def draw(path):
    """The parts of the page of the result at path (ReportError for a file it cannot open). An older
    or partial file that its type's page cannot read gets a warning saying so instead."""
    with open_result(path) as f:
        record, module = run_record(path, f), result_type(f)
        inputs = result_tree.tables(f["inputs"], "inputs") if "inputs" in f else []
        everything = result_tree.tables(f)
        if module is None:
            return Drawn(record, [], [], [], [], False, inputs, everything)
        try:
            tables = module.tables(f)
            figures = [(c, figure_file.png(fig)) for c, fig in module.figures(f)]
            warned = module.warnings(f)
        except Exception as error:
            return Drawn(record, [], [], [f"the {module.RESULT_TYPE} page could not be drawn from this file "
                                          f"({type(error).__name__}: {error}); everything in it follows"], [], False,
                         inputs, everything)
        try:
            headline = module.headline(f) if hasattr(module, "headline") else []
        except Exception as error:  # the page stands without it
            headline, warned = [], warned + [f"the page's headline could not be drawn ({type(error).__name__}: {error})"]
        return Drawn(record, tables, figures, warned, headline, True, inputs, everything)


def headline_html(d):
    return "".join(f"<p class=\"headline\">{html.escape(h)}</p>" for h in d.headline)


def page_html(d):
    header = table_html(result_tree.Table("run-record", "Run", ["", ""], [[k, v] for k, v in d.record.items()]))
    title = f"jointcal report: {d.record['result type']} — {d.record['result file']}"
    if d.drawn:
        estimates = "<h2>Estimates</h2>" + headline_html(d) + "".join(table_html(t) for t in d.tables)
        figures = "<h2>Figures</h2>" + "".join(f"<figure>{image_html(c, png)}<figcaption>{html.escape(c)}</figcaption>"
                                               f"</figure>" for c, png in d.figures)
    else:
        estimates, figures = ("" if d.warnings else "<p>jointcal has no page for this file's type; everything in it "
                              "follows.</p>"), ""
    items = "".join(f"<li>{html.escape(w)}</li>" for w in d.warnings) or "<li>none</li>"
    inputs = "".join(table_html(t) for t in d.inputs)
    return (f'<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>'
            f"<style>{STYLE}</style></head><body><h1>{html.escape(title)}</h1>{header}{estimates}"
            f'<h2>Warnings</h2><ul class="warnings" id="warnings">{items}</ul>{figures}'
            + (f"<h2>Inputs</h2>{inputs}" if inputs else "")
            + f"<details{'' if d.drawn else ' open'}><summary>Everything in the file</summary>"
            + "".join(table_html(t) for t in d.everything) + "</details></body></html>\n")


def write_html(path, content):
    with open(path, "w", encoding="utf-8") as stream:
        stream.write(content)


def write_page(result, out):
    """The page of the result at out (ReportError for a file it cannot open)."""
    write_html(out, page_html(draw(result)))


def page_path(result):
    return os.path.splitext(result)[0] + ".html"


# The tables of a page that the index repeats: the estimates and the fit's quality.
KEY_TABLES = ("estimates", "fit-quality", "ranking", "nested")


def key_results_html(d, link):
    """A result's entry in the index: what it says, its key tables (ids prefixed by the result's
    name), its number of warnings and a thumbnail of each figure, linking to its page."""
    stem = os.path.splitext(d.record["result file"])[0]
    tables = "".join(table_html(t._replace(id=f"{stem}-{t.id}")) for t in d.tables if t.id in KEY_TABLES)
    warned = len(d.warnings)
    warnings_line = (f'<p class="warning-count"><a href="{html.escape(link)}#warnings">{warned} warning'
                     f'{"" if warned == 1 else "s"}</a></p>') if warned else '<p class="warning-count">no warnings</p>'
    thumbnails = "".join(f'<a href="{html.escape(link)}">{image_html(c, png, 240)}</a>' for c, png in d.figures)
    return (f'<section class="result"><h2><a href="{html.escape(link)}">{html.escape(d.record["result type"])}</a>: '
            f'{html.escape(d.record["result file"])}</h2>{headline_html(d)}{tables}{warnings_line}'
            f'<div class="thumbnails">{thumbnails}</div><p><code>{html.escape(d.record["command line"])}</code></p>'
            f"</section>")


def write_index(index, results):
    """Each result's page beside it and the index: each result's key results, linking to its page;
    a result that cannot be read is listed with its message. Returns the messages."""
    sections, messages = [], []
    for result in results:
        try:
            d = draw(result)
            write_html(page_path(result), page_html(d))
            link = os.path.relpath(page_path(result), os.path.dirname(os.path.abspath(index)) or ".")
            sections.append(key_results_html(d, link))
        except ReportError as error:
            messages.append(str(error))
            sections.append(f'<section class="result"><h2>(no report): {html.escape(os.path.basename(result))}</h2>'
                            f"<p>{html.escape(str(error))}</p></section>")
    write_html(index, f'<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>jointcal reports</title>'
                      f"<style>{STYLE}</style></head><body><h1>jointcal reports</h1>"
                      f"<p>The key results of each result file; its page has the rest.</p>{''.join(sections)}"
                      f"</body></html>\n")
    return messages


def main(argv):
    try:
        if len(argv) >= 3 and argv[0] == "--index":
            messages = write_index(argv[1], argv[2:])
            for m in messages:
                print(f"jointcal: {m}", file=sys.stderr)
            return 1 if messages else 0
        if len(argv) != 2:
            print(__doc__, file=sys.stderr)
            return 2
        write_page(argv[0], argv[1])
        return 0
    except ReportError as error:
        print(f"jointcal: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    # A quantity that is undefined everywhere (a feature never found) is drawn as a gap, not a warning.
    warnings.filterwarnings("ignore", message="All-NaN", category=RuntimeWarning)
    sys.exit(main(sys.argv[1:]))

"""Pieces the validation scripts and the study write their results with: markdown tables,
the machine and date a result was measured on, the command line of the script, and the
options every validation script takes.

Usage
    parser = report.validation_options(__doc__, "damBreak")
    options = parser.parse_args()
    report.write_markdown(path, "# damBreak", [report.provenance(), report.table(head, rows)])
"""

import argparse
import datetime
import math
import os
import platform
import shlex
import sys

import caseRunner
import readers

DOCS_DIR = os.path.join(caseRunner.PROJECT_DIR, "docs")
FIGURES_DIR = os.path.join(DOCS_DIR, "validation")


def validation_options(description, tutorial):
    """The options of tutorials/<tutorial>/validate, OpenFOAM-style single dashes."""
    parser = argparse.ArgumentParser(prog="tutorials/%s/validate" % tutorial,
                                     description=description,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-case", metavar="DIR",
                        help="validate this finished run (e.g. the tutorial after ./Allrun) "
                             "instead of running a copy under the scratch folder")
    parser.add_argument("-l0", type=float, help="run the copy at this spacing (m)")
    parser.add_argument("-endTime", type=float, help="run the copy to this time (s)")
    parser.add_argument("-rerun", action="store_true",
                        help="solve again even if a finished run with the same settings exists")
    parser.add_argument("-output", metavar="DIR", default=FIGURES_DIR,
                        help="where the PNGs and the markdown go (default docs/validation)")
    return parser


def command_line():
    return " ".join(shlex.quote(word) for word in [os.path.relpath(sys.argv[0], caseRunner.PROJECT_DIR)]
                    + sys.argv[1:])


def machine():
    """CPU model, core count and load: the run times below depend on them."""
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as stream:
            for line in stream:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    return "%s, %d cores, load average %.1f at the end" % (model, os.cpu_count() or 0, load)


def solver_time(folder):
    """The run's wall time, steps and cost from its log.mpsSolve, as one phrase."""
    path = os.path.join(folder, "log.mpsSolve")
    if not os.path.isfile(path):
        return "not known (no log.mpsSolve)"
    log = readers.read_solver_log(path)
    return "%.0f s, %d steps, %.1f us per fluid particle-step" % (
        log["wallTime"], log["steps"], log["usPerParticleStep"])


def provenance(run_seconds=None):
    """The date, machine, command and (if given) solver wall time of a result."""
    lines = ["- Date: %s UTC" % datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"),
             "- Machine: %s" % machine(),
             "- Command: `%s`" % command_line()]
    if run_seconds is not None:
        lines.append("- mpsSolve wall time: %s" % run_seconds)
    return "\n".join(lines)


def table(head, rows):
    """A markdown table; floats are written with 4 significant digits."""
    def cell(value):
        return "%.4g" % value if isinstance(value, float) else str(value)
    lines = ["| " + " | ".join(head) + " |", "|" + "|".join("---" for _ in head) + "|"]
    lines += ["| " + " | ".join(cell(v) for v in row) + " |" for row in rows]
    return "\n".join(lines)


def write_markdown(path, title, sections):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as stream:
        stream.write(title + "\n\n" + "\n\n".join(sections) + "\n")
    print("wrote", os.path.relpath(path, caseRunner.PROJECT_DIR))


def pyplot():
    """matplotlib's pyplot without a display; a clear message when it is missing."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("matplotlib is missing: run the plots with Debian's /usr/bin/python3 after "
                 "'sudo etc/installDependencies --plots'")
    return plt


def clip_axis(axis, series, low, high, name):
    """Limits the y axis to [low, high] and says so in the corner when the series' largest
    value is off the scale: single-step spikes must not hide the rest of a history."""
    highest = max((v for v in series if not math.isnan(v)), default=math.nan)
    if highest > high:
        axis.text(0.99, 0.92, "largest %s = %.3g (off the scale)" % (name, highest),
                  transform=axis.transAxes, ha="right", va="top", fontsize=8)
    axis.set_ylim(low, high)


def save_figure(figure, path):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    figure.savefig(path, dpi=110, bbox_inches="tight")
    print("wrote", os.path.relpath(path, caseRunner.PROJECT_DIR))

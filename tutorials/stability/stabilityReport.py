"""Writes the results of tutorials/stability/Allreport: a table of the stable-means figures
per case and variant into the results block of docs/stability.md (between the lines
'<!-- results: begin -->' and '<!-- results: end -->', everything else is kept), and one
figure per case (energy change and minimum pair distance over time, one line per variant)
as <figures>/<case>.png when matplotlib is installed. The table needs only the standard
library.

Usage
    python3 stabilityReport.py --runs RUNS --markdown docs/stability.md \
        --figures docs/stability --note "what was run, where, when"
    RUNS holds one folder per run: RUNS/<case>/<variant>/ as left by runCase.
"""

import argparse
import os
import sys

import stability

BEGIN = "<!-- results: begin -->"
END = "<!-- results: end -->"

COLUMNS = ("variant", "l0 (m)", "end (s)", "outcome", "NaN", "lost", "outflow", "min pair / l0",
           "max speed / sqrt(2gH)", "max energy growth", "non-converged", "density error max",
           "density error mean", "deep surface", "wall (s)")


def number(value, digits=3):
    if value is None:
        return "-"
    return "%.*g" % (digits, value)


def outcome(figures):
    if figures["reached"] is None:
        return "no statistics (%s)" % (figures["fatal"] or "exit %d" % figures["status"])
    reached = "ran to %s s" % number(figures["reached"], 4)
    if figures["fatal"]:
        # The table cell must stay on one line and short; the full text is in the log.
        text = figures["fatal"].replace("|", "/")
        return "stopped at %s s: %s" % (number(figures["reached"], 4),
                                        text if len(text) < 160 else text[:157] + "...")
    if figures["status"] != 0:
        return reached + ", but its Allrun failed (exit %d)" % figures["status"]
    return reached


def nan_cell(figures):
    if figures["nonFiniteOutput"]:
        return "**in output**"
    if figures["fatal"] and "non-finite" in figures["fatal"]:
        return "caught"
    return "no"


def count(value):
    return "-" if value is None else "%d" % value


def row(variant, figures):
    growth = figures["maxEnergyGrowth"]
    cells = (variant, number(figures["l0"]), number(figures["endTime"]), outcome(figures),
             nan_cell(figures), count(figures["lost"]), count(figures["outflow"]),
             number(figures["minPairDistance"]),
             number(figures["maxSpeedRatio"]),
             "-" if growth is None else "%+.3g %%" % (100 * growth),
             count(figures["nonConverged"]), number(figures["densityErrorMax"]),
             number(figures["densityErrorMean"]), count(figures["deepSurfaceMax"]),
             number(figures["wallTime"], 4))
    return "| " + " | ".join(cells) + " |"


def plot(case, runs, path):
    """Energy change and minimum pair distance against time; False without matplotlib."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    figure, (energy, distance) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    for k, (variant, run) in enumerate(runs):
        data = stability.series(run, "energyChange", "minPairDistance")
        if data is None or not data[0]:
            continue
        width = max(2.4 - 0.6 * k, 0.6)  # later lines thinner: identical runs stay visible
        energy.plot(data[0], [100 * e for e in data[1]], label=variant, linewidth=width)
        distance.plot(data[0], data[2], label=variant, linewidth=width)
    # Growth ranges from a fraction of a per cent to blow-ups by orders of magnitude.
    energy.set_yscale("symlog", linthresh=1)
    energy.set_ylabel("(E - E0) / E0 (%), log beyond 1 %")
    energy.axhline(0, color="grey", linewidth=0.5)
    energy.legend(fontsize=8)
    energy.set_title(case)
    distance.set_ylim(0, 1.2)  # above l0 only when the fluid has scattered
    distance.set_ylabel("min pair distance / l0")
    distance.axhline(0.3, color="grey", linewidth=0.5, linestyle="--")
    distance.set_xlabel("t (s)")
    figure.tight_layout()
    figure.savefig(path, dpi=90)
    plt.close(figure)
    return True


def collect(runs_dir):
    """[(case, [(variant, run folder), ...]), ...] in the order Allreport ran them."""
    order_file = os.path.join(runs_dir, "order")
    if os.path.exists(order_file):
        entries = [line.split() for line in open(order_file) if line.strip()]
    else:
        entries = [(case, variant) for case in sorted(os.listdir(runs_dir))
                   if os.path.isdir(os.path.join(runs_dir, case))
                   for variant in sorted(os.listdir(os.path.join(runs_dir, case)))]
    cases = []
    for case, variant in entries:
        run = os.path.join(runs_dir, case, variant)
        if not os.path.exists(os.path.join(run, "runInfo")):
            continue
        if not cases or cases[-1][0] != case:
            cases.append((case, []))
        cases[-1][1].append((variant, run))
    return cases


def results(cases, figures_dir, markdown_dir, note):
    lines = [BEGIN, "", note, ""]
    for case, runs in cases:
        lines += ["### " + case, "",
                  "| " + " | ".join(COLUMNS) + " |",
                  "|" + "---|" * len(COLUMNS)]
        lines += [row(variant, stability.summarise(run)) for variant, run in runs]
        lines.append("")
        if figures_dir:
            os.makedirs(figures_dir, exist_ok=True)
            png = os.path.join(figures_dir, case + ".png")
            if plot(case, runs, png):
                lines += ["![%s: energy and minimum pair distance](%s)"
                          % (case, os.path.relpath(png, markdown_dir)), ""]
            else:
                print("no figure for %s: matplotlib is not installed for %s"
                      % (case, sys.executable))
    lines.append(END)
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", required=True)
    parser.add_argument("--markdown", required=True)
    parser.add_argument("--figures")
    parser.add_argument("--note", default="")
    args = parser.parse_args()

    text = open(args.markdown).read()
    if BEGIN not in text or END not in text or text.index(BEGIN) > text.index(END):
        sys.exit("%s: expected the lines '%s' and '%s' around the results"
                 % (args.markdown, BEGIN, END))
    cases = collect(args.runs)
    if not cases:
        sys.exit("%s: no run folders <case>/<variant>/ with a runInfo" % args.runs)
    block = results(cases, args.figures, os.path.dirname(os.path.abspath(args.markdown)),
                    args.note)
    before = text[:text.index(BEGIN)]
    after = text[text.index(END) + len(END):].lstrip("\n")
    with open(args.markdown, "w") as stream:
        stream.write(before + block + ("\n" + after if after else ""))
    print("wrote %s (%d cases)" % (args.markdown, len(cases)))


if __name__ == "__main__":
    main()

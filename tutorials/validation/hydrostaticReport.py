"""The still-water validation of tutorials/hydrostatic (2D) and tutorials/hydrostatic3D:
the bed sensor against rho g (H - l0/2) (it reads the first fluid layer, l0/2 above the
bed) and its time history, the probes' pressure against rho g (H - y), and the velocity
noise (RMS probe speed). Errors are of pressures averaged over the second half of the run,
in units of rho g H."""

import os

import caseMetrics
import readers
import report
import variants


def main(description, tutorial, depth):
    """Runs (or reuses, or takes from -case) the tutorial, prints the metrics and writes
    docs/validation/<tutorial>.md and <tutorial>_bed.png."""
    options = report.validation_options(description, tutorial).parse_args()
    folder = options.case or variants.run(tutorial, options.l0, "default",
                                          options.endTime, reuse=not options.rerun)
    m = caseMetrics.hydrostatic(folder, depth)
    l0 = caseMetrics.case_l0(folder)
    heights = [y for _x, y, _z in readers.probe_locations(folder, "pressure", "p")]
    rows = [["bed sensor (first fluid layer)", m["bedError"]],
            ["bed sensor, RMS of the single samples' error", m["bedRms"]]]
    rows += [["probe at y = %g m" % y, e] for y, e in zip(heights, m["probeErrors"])]
    rows.append(["RMS probe speed / sqrt(g H)", m["speedRms"] / m["speedScale"]])
    rows.append(["the free surface's offset, -l0 / (2 H)", -l0 / 2 / depth])
    summary = report.table(["quantity (mean over the second half of the run)",
                            "error / (rho g H)"], rows)
    print(summary)

    plt = report.pyplot()
    t, bed = m["bedHistory"]
    figure, axis = plt.subplots(figsize=(7, 3.5))
    axis.plot(t, bed, lw=0.8, label="bed sensor, mpsSolve (l0 = %g m)" % l0)
    axis.axhline(1 - l0 / 2 / depth, color="k", ls="--", label="rho g (H - l0/2)")
    axis.set_xlabel("t (s)")
    axis.set_ylabel("p / (rho g H)")
    axis.legend(fontsize=8)
    axis.set_title("Still water (%s), H = %g m: bed pressure" % (tutorial, depth))
    figure_name = tutorial + "_bed.png"
    report.save_figure(figure, os.path.join(options.output, figure_name))
    report.write_markdown(
        os.path.join(options.output, tutorial + ".md"),
        "# %s: measured by tutorials/%s/validate" % (tutorial, tutorial),
        [report.provenance(report.solver_time(folder)),
         "Run: `%s`, l0 = %g m, run status: %s." % (folder, l0, caseMetrics.stability(folder)),
         summary, "![bed pressure](%s)" % figure_name])

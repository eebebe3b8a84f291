"""The stability figures of one run of a tutorials/stability case, from what the run left:
runInfo (written by runCase), log.mpsSolve and the solverStatistics function object's file
postProcessing/statistics/<startTime>/solverStatistics.dat. Pure Python (stdlib), so any
python3 computes them.

Usage
    import stability
    figures = stability.summarise("build/stabilityReport/damBreak-all")
    figures["minPairDistance"], figures["maxEnergyGrowth"], ...
"""

import glob
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "validation"))
import readers  # noqa: E402  (tutorials/validation: the shared column reader)


def read_statistics(path):
    """(header, columns): header maps the '# key value' lines before the column line to
    floats; columns maps each column name of the last '#' line to its list of values."""
    header = {}
    names = None
    with open(path) as stream:
        for line in stream:
            if not line.startswith("#"):
                break
            words = line[1:].split()
            if len(words) == 2:
                header[words[0]] = float(words[1])
            else:
                names = words
    if names is None:
        raise ValueError("%s: no '# time step ...' column line" % path)
    columns = readers.read_columns(path)
    if len(columns) != len(names):
        raise ValueError("%s: %d column names but %d columns" % (path, len(names), len(columns)))
    return header, dict(zip(names, columns))


def statistics_file(run):
    """The run's solverStatistics.dat (the first start time if it was restarted)."""
    found = sorted(glob.glob(os.path.join(run, "postProcessing", "statistics", "*",
                                          "solverStatistics.dat")))
    return found[0] if found else None


def read_run_info(run):
    """runInfo's 'key value' lines as a dict of strings."""
    info = {}
    with open(os.path.join(run, "runInfo")) as stream:
        for line in stream:
            key, _, value = line.strip().partition(" ")
            if key:
                info[key] = value
    return info


def solver_log(run):
    """(fatal message or None, solver seconds or None) from log.mpsSolve."""
    path = os.path.join(run, "log.mpsSolve")
    if not os.path.exists(path):
        return "no log.mpsSolve", None
    with open(path, errors="replace") as stream:
        text = stream.read()
    fatal = re.search(r"--> FATAL ERROR: *(.*)", text)
    seconds = re.search(r"^ExecutionTime = ([0-9.eE+-]+) s", text, re.MULTILINE)
    return (fatal.group(1).strip() if fatal else None,
            float(seconds.group(1)) if seconds else None)


def finite(values):
    return all(math.isfinite(v) for v in values)


def summarise(run):
    """The stable-means figures of one run, as a dict (None where the run has no data)."""
    info = read_run_info(run)
    fatal, solver_seconds = solver_log(run)
    figures = {
        "case": info.get("case"), "l0": float(info.get("l0", "nan")),
        "endTime": float(info.get("endTime", "nan")), "models": info.get("models", ""),
        "status": int(info.get("status", "-1")), "wallTime": float(info.get("wallTime", "nan")),
        "solverTime": solver_seconds, "fatal": fatal, "reached": None, "steps": 0,
        "nonFiniteOutput": None, "lost": None, "outflow": None, "minPairDistance": None, "maxSpeedRatio": None,
        "maxEnergyGrowth": None, "finalEnergyChange": None, "nonConverged": None,
        "maxPressureIterations": None, "densityErrorMax": None, "densityErrorMean": None,
        "deepSurfaceMax": None,
    }
    path = statistics_file(run)
    if path is None:
        return figures
    header, columns = read_statistics(path)
    time = columns["time"]
    if not time:
        return figures
    figures.update({
        "reached": time[-1],
        "steps": len(time),
        "nonFiniteOutput": not all(finite(values) for name, values in columns.items()
                                   if name not in ("energyChange", "speedRatio",
                                                   "minPairDistance"))
                           or any(math.isnan(d) for d in columns["minPairDistance"]),
        # Outflow through the domain's open faces is by design (runs before it existed: none).
        "outflow": int(columns["outflow"][-1]) if "outflow" in columns else 0,
        "lost": int(columns["removed"][-1] - (columns["outflow"][-1] if "outflow" in columns else 0)),
        "minPairDistance": min(columns["minPairDistance"]),  # inf: no pair at all
        "maxSpeedRatio": max(columns["speedRatio"]),
        "maxEnergyGrowth": max(columns["energyChange"]),
        "finalEnergyChange": columns["energyChange"][-1],
        "nonConverged": sum(1 for flag in columns["pressureConverged"] if flag == 0),
        "maxPressureIterations": int(max(columns["pressureIterations"])),
        "densityErrorMax": max(columns["densityDeviationMax"]),
        "densityErrorMean": sum(columns["densityDeviation"]) / len(time),
        "deepSurfaceMax": int(max(columns["deepSurface"])),
        "initialEnergy": header.get("initialEnergy"),
        "height": header.get("height"),
    })
    return figures


def series(run, *names):
    """The named columns of the run's statistics (time first), or None without a file."""
    path = statistics_file(run)
    if path is None:
        return None
    _, columns = read_statistics(path)
    return [columns["time"]] + [columns[name] for name in names]

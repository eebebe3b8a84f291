"""Readers for the files the validation scripts compare: OpenFOAM-style sampler output
written by mpsSolve/mpsProbes (postProcessing/<name>/<startTime>/<field>), and the
reference data in ../shared/data (two columns, '#' comment lines)."""

import os


def read_columns(path):
    """Whitespace-separated numeric columns, '#' lines skipped; returns a list of columns."""
    columns = None
    with open(path) as stream:
        for number, line in enumerate(stream, 1):
            text = line.strip()
            if not text or text.startswith("#"):
                continue
            try:
                values = [float(word) for word in text.split()]
            except ValueError:
                raise ValueError("%s:%d: expected numbers, found '%s'" % (path, number, text))
            if columns is None:
                columns = [[] for _ in values]
            if len(values) != len(columns):
                raise ValueError("%s:%d: expected %d columns, found %d"
                                 % (path, number, len(columns), len(values)))
            for column, value in zip(columns, values):
                column.append(value)
    if columns is None:
        raise ValueError("%s: no data" % path)
    return columns


def read_probes(path):
    """A scalar sampler file (`# Probe i (x y z)` lines, a `# Time` header, then rows):
    returns (times, [series per probe]) with NaN where the sampler wrote NaN."""
    columns = read_columns(path)
    return columns[0], columns[1:]


def sampler_series(case, name, field):
    """Joins every <startTime> folder of postProcessing/<name> (restarts start new ones)
    into one series of the given field, later folders replacing overlapping times."""
    root = os.path.join(case, "postProcessing", name)
    if not os.path.isdir(root):
        raise FileNotFoundError("no sampler output %s" % root)
    starts = sorted(os.listdir(root), key=float)
    times, series = [], None
    for start in starts:
        t, values = read_probes(os.path.join(root, start, field))
        keep = [k for k, tk in enumerate(times) if tk < t[0]] if t else range(len(times))
        times = [times[k] for k in keep] + t
        if series is None:
            series = values
        else:
            series = [[old[k] for k in keep] + new for old, new in zip(series, values)]
    return times, series


def shared_data_dir():
    """The reference data folder: $MPS_SHARED_DATA_DIR, else ../shared/data beside the project."""
    here = os.path.dirname(os.path.abspath(__file__))
    default = os.path.normpath(os.path.join(here, "..", "..", "..", "shared", "data"))
    return os.environ.get("MPS_SHARED_DATA_DIR", default)


# Lobovsky et al. (2014) files are numbered differently from the sensors (data README).
LOBOVSKY_SENSOR_FILES = {1: 5, 2: 4, 3: 2, 4: 1}


def lobovsky_pressure(sensor):
    """Measured P* = p/(rho g H) against t* = t sqrt(g/H) at sensor 1-4 (one run)."""
    path = os.path.join(shared_data_dir(), "lobovsky2014_TNL-SPH", "pressure",
                        "Fig18_peak_event_5_sensors_%d.dat" % LOBOVSKY_SENSOR_FILES[sensor])
    t, p = read_columns(path)
    return t, p

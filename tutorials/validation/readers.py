"""Readers for the files the validation scripts compare: OpenFOAM-style sampler output
written by mpsSolve/mpsProbes (postProcessing/<name>/<startTime>/<field>), the tools'
logs, the particle fields of time folders, and the reference data in etc/data (columns
after '#' comment lines or a text header)."""

import os
import re
import struct


def read_columns(path, header_lines=0):
    """Whitespace-separated numeric columns, '#' lines and the first `header_lines` lines
    (a text header) skipped; returns a list of columns."""
    columns = None
    with open(path) as stream:
        for number, line in enumerate(stream, 1):
            text = line.strip()
            if number <= header_lines or not text or text.startswith("#"):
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


def read_field(case, time, name):
    """A particle field of a time folder, ascii or binary: a list of numbers (scalar and
    label fields) or of (x, y, z) tuples (vector fields)."""
    path = os.path.join(case, time, name)
    with open(path, "rb") as stream:
        data = stream.read()
    header = data.decode("latin-1")
    kind = re.search(r"class\s+(\w+)Field;", header)
    form = re.search(r"format\s+(\w+);", header)
    start = re.search(r"\n(\d+)\n\(", header[header.index("FoamFile"):])
    if not (kind and form and start):
        raise ValueError("%s: expected a FoamFile header with class and format, then a count and '('" % path)
    count = int(start.group(1))
    at = header.index("FoamFile") + start.end()
    width = 3 if kind.group(1) == "vector" else 1
    if form.group(1) == "binary":
        code = "<%d%s" % (count * width, "q" if kind.group(1) == "label" else "d")
        values = list(struct.unpack_from(code, data, at))
    else:
        body = header[at:header.index(")", at) if width == 1 else header.index("\n)", at)]
        values = [float(word) for word in body.replace("(", " ").replace(")", " ").split()]
    if len(values) != count * width:
        raise ValueError("%s: expected %d values, found %d" % (path, count * width, len(values)))
    return values if width == 1 else [tuple(values[k:k + 3]) for k in range(0, len(values), 3)]


def read_probes(path):
    """A sampler file (`# Probe i (x y z)` lines, a `# Time` header, then rows): returns
    (times, [series per probe]) with NaN where the sampler wrote NaN. Vector fields, written
    as `(x y z)`, give a series of (x, y, z) tuples per probe."""
    with open(path) as stream:
        vector = any("(" in line for line in stream if not line.startswith("#"))
    if not vector:
        columns = read_columns(path)
        return columns[0], columns[1:]
    times, series = [], None
    with open(path) as stream:
        for number, line in enumerate(stream, 1):
            if line.startswith("#") or not line.strip():
                continue
            head, _, rest = line.partition("(")
            groups = [group.split() for group in ("(" + rest).replace("(", " ").split(")")[:-1]]
            try:
                row = [tuple(float(word) for word in group) for group in groups]
                times.append(float(head))
            except ValueError:
                raise ValueError("%s:%d: expected a time and (x y z) vectors, found '%s'"
                                 % (path, number, line.strip()))
            if series is None:
                series = [[] for _ in row]
            if len(row) != len(series) or any(len(v) != 3 for v in row):
                raise ValueError("%s:%d: expected %d vectors of 3 components"
                                 % (path, number, len(series)))
            for column, value in zip(series, row):
                column.append(value)
    return times, series


def probe_locations(case, name, field):
    """The (x, y, z) of each `# Probe i (x y z)` header line of the sampler's first file."""
    root = os.path.join(case, "postProcessing", name)
    first = sorted(os.listdir(root), key=float)[0]
    locations = []
    with open(os.path.join(root, first, field)) as stream:
        for line in stream:
            if line.startswith("# Probe") or line.startswith("# Gauge"):
                inside = line[line.index("(") + 1:line.index(")")]
                locations.append(tuple(float(word) for word in inside.split()))
    return locations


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


def rigid_body_state(case, name, body):
    """The rows of postProcessing/<name>/<start>/<body>.dat (rigidBodyState), later start
    folders replacing overlapping times, as a dict of columns: t, centre, rotation, U,
    omega, force, moment (each vector a list of (x, y, z))."""
    root = os.path.join(case, "postProcessing", name)
    rows = []
    for start in sorted(os.listdir(root), key=float):
        columns = read_columns(os.path.join(root, start, body + ".dat"))
        new = list(zip(*columns))
        rows = [r for r in rows if r[0] < new[0][0]] + new
    result = {"t": [r[0] for r in rows]}
    for k, key in enumerate(("centre", "rotation", "U", "omega", "force", "moment")):
        result[key] = [r[1 + 3 * k:4 + 3 * k] for r in rows]
    return result


def read_l0(path):
    """The `l0 <value>;` entry of a generateDict or constant/lattice."""
    with open(path) as stream:
        match = re.search(r"^\s*l0\s+([^;\s]+)\s*;", stream.read(), re.MULTILINE)
    if not match:
        raise ValueError("%s: no 'l0 <value>;' entry" % path)
    return float(match.group(1))


def data_dir():
    """The reference data folder: $MPS_DATA_DIR, else the project's etc/data (its README
    gives each file's source)."""
    here = os.path.dirname(os.path.abspath(__file__))
    default = os.path.normpath(os.path.join(here, "..", "..", "etc", "data"))
    return os.environ.get("MPS_DATA_DIR", default)


# Lobovsky et al. (2014) files are numbered differently from the sensors (data README).
LOBOVSKY_SENSOR_FILES = {1: 5, 2: 4, 3: 2, 4: 1}


def lobovsky_pressure(sensor):
    """Measured P* = p/(rho g H) against t* = t sqrt(g/H) at sensor 1-4 (one run)."""
    path = os.path.join(data_dir(), "lobovsky2014_TNL-SPH", "pressure",
                        "Fig18_peak_event_5_sensors_%d.dat" % LOBOVSKY_SENSOR_FILES[sensor])
    t, p = read_columns(path)
    return t, p


def martin_moyce_front(name="pysph_mm_n2eq2_a2.25in_fig3.dat"):
    """Measured surge front Z = z/a against T = t sqrt(2g/a), n^2 = 2 (data README)."""
    t, z = read_columns(os.path.join(data_dir(), "martin_moyce1952", name))
    return t, z


# The MARIN record labels its height columns H1-H4, but the first and the third are the
# gauges at x = 1.488 m (H3) and 0.496 m (H1) (data README): gauge -> column.
MARIN_GAUGE_COLUMNS = {1: 3, 2: 2, 3: 1, 4: 4}


def marin_wave_gauges():
    """Measured water depth (m) at the MARIN gauges H1-H4 against t (s): (t, {gauge: depths})."""
    columns = read_columns(os.path.join(data_dir(), "marin2005", "waveGauges.dat"), header_lines=1)
    return columns[0], {gauge: columns[column] for gauge, column in MARIN_GAUGE_COLUMNS.items()}


def kleefsman_pressure(sensor):
    """Measured P* = p/(rho g H) against t* = t sqrt(g/H) at the box's sensor P1 or P3
    (Kleefsman et al. 2005, digitised by pysph: the only two with public positions)."""
    if sensor not in (1, 3):
        raise KeyError("no measured pressure for sensor P%s: the data has P1 and P3" % sensor)
    t, p = read_columns(os.path.join(data_dir(), "marin2005", "pysph_kleefsman2005_p%d.dat" % sensor))
    return t, p


def read_generator_log(path):
    """What log.mpsGenerate says it made: per shape (`<index> <name> <type> <role>  fluid N,
    wall N, dummy N [(M of its K sites taken by other shapes)]`) the particles it kept and
    the sites others took, {"shapes": {name: {"type", "role", "fluid", "wall", "dummy",
    "taken"}}}, and the particles written (`Particles: N (fluid N, wall N, dummy N)`) as
    "particles", "fluid", "wall", "dummy"."""
    shape_line = re.compile(r"^\s+\d+\s+(\S+)\s+(\S+)\s+(\S+)\s+fluid (\d+), wall (\d+), dummy (\d+)"
                            r"(?: \((\d+) of its \d+ sites taken by other shapes\))?\s*$")
    total_line = re.compile(r"^Particles: (\d+) \(fluid (\d+), wall (\d+), dummy (\d+)\)")
    result = {"shapes": {}}
    in_shapes = False
    with open(path) as stream:
        for line in stream:
            shape, total = shape_line.match(line), total_line.match(line)
            if line.startswith("Shapes ("):
                in_shapes = True
            elif in_shapes and shape:
                name, kind, role, fluid, wall, dummy, taken = shape.groups()
                result["shapes"][name] = {"type": kind, "role": role, "fluid": int(fluid),
                                          "wall": int(wall), "dummy": int(dummy),
                                          "taken": int(taken or 0)}
            else:
                in_shapes = False
                if total:
                    result.update(zip(("particles", "fluid", "wall", "dummy"), map(int, total.groups())))
    if not result["shapes"] or "particles" not in result:
        raise ValueError("%s: no per-shape counts or no 'Particles: ...' line: did mpsGenerate "
                         "finish?" % path)
    return result


def read_solver_log(path):
    """The summary mpsSolve prints at the end of its log: wall time, steps, the per-stage
    seconds, fluid particle-steps, us per particle-step, removed particles (and of them the
    outflow through the domain's open faces) and failed solves, and the fluid particles it started with. A log without the summary (a run that stopped) is an error naming the file."""
    summary = {"stages": {}}
    in_stages = False
    with open(path) as stream:
        for line in stream:
            words = line.split()
            if line.startswith("Starting from time ") and " fluid, " in line:
                summary["fluidParticles"] = int(line.split(":")[1].split()[0])
            elif line.startswith("ExecutionTime = "):
                summary["wallTime"] = float(words[2])
                summary["steps"] = int(words[4].lstrip("("))
                summary["stages"] = {}
                in_stages = False
            elif line.startswith("Stage times:"):
                in_stages = True
            elif in_stages and len(words) == 4 and words[0] not in ("stage", "total"):
                summary["stages"][words[0]] = float(words[1])
            elif line.startswith("Fluid particle-steps: "):
                in_stages = False
                summary["particleSteps"] = float(words[2].rstrip(","))
                summary["usPerParticleStep"] = float(words[-4])
            elif line.startswith("Particles removed"):
                # "...: N, of which M through its open faces; ...: F" (M absent before outflow existed)
                counts = line.split(":")[1].split(";")[0]
                summary["removed"] = int(counts.split(",")[0])
                summary["outflow"] = int(counts.split("of which")[1].split()[0]) if "of which" in counts else 0
                summary["failedSolves"] = int(line.rsplit(":", 1)[1])
    if "usPerParticleStep" not in summary:
        raise ValueError("%s: no run summary (expected 'ExecutionTime = ...' and "
                         "'Fluid particle-steps: ...' lines): did the run finish?" % path)
    return summary

"""Runs a copy of a tutorial with some dictionary entries changed: the study, the validation
scripts and the tutorial tests all use it, so a run means the same everywhere.

Description
    A run is a copy of the tutorial's system/ and constant/ inputs in its own folder, with
    entries replaced in place (`key value;` lines, first occurrence, so comments and
    layout stay), then mpsGenerate and mpsSolve (and any further tools) writing
    log.<tool>, their CPU times going to cpuTime.json. A finished run leaves `run.json`
    with what it was made from (the tutorial's inputs, the changes, the tools' binaries);
    asking again for the same run reuses it instead of solving again, so an edited
    tutorial or a rebuilt solver is solved again.

Usage
    import caseRunner
    changes = {"system/generateDict": {"l0": "0.02"}, "system/controlDict": {"endTime": "0.6"}}
    folder = caseRunner.run_case("tutorials/damBreak", "/tmp/runs/damBreak-coarse", changes)
    log = readers.read_solver_log(os.path.join(folder, "log.mpsSolve"))
"""

import hashlib
import json
import os
import re
import resource
import shutil
import subprocess
import tempfile

CPU_TIMES = "cpuTime.json"
PROJECT_DIR = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def scratch_dir():
    """Where runs live: $MPS_SCRATCH_DIR, else mps-runs in the system's temporary folder."""
    return os.environ.get("MPS_SCRATCH_DIR", os.path.join(tempfile.gettempdir(), "mps-runs"))


def tool_environment():
    """The environment with the suite's tools on PATH: $MPS_BINARY_DIR, else build/bin; one
    OpenMP thread unless OMP_NUM_THREADS says otherwise, so that costs compare like with
    like on a shared machine."""
    env = dict(os.environ)
    env.setdefault("OMP_NUM_THREADS", "1")
    binaries = env.get("MPS_BINARY_DIR", os.path.join(PROJECT_DIR, "build", "bin"))
    env["PATH"] = binaries + os.pathsep + env.get("PATH", "")
    return env


def set_entry(path, key, value):
    """Replaces the value of the first `key value;` line of a dictionary file."""
    with open(path) as stream:
        text = stream.read()
    pattern = re.compile(r"^(\s*%s\s+)[^;]*;" % re.escape(key), re.MULTILINE)
    changed, count = pattern.subn(lambda match: match.group(1) + value + ";", text, count=1)
    if count == 0:
        raise KeyError("%s: no entry '%s' to change (expected a line '%s <value>;')"
                       % (path, key, key))
    with open(path, "w") as stream:
        stream.write(changed)


def prepare_case(tutorial, folder, changes):
    """Copies the tutorial's inputs into a fresh `folder` and applies `changes`:
    {relative file: {key: value}}, {relative file: callable(text) -> text}, or a list of
    these applied in order."""
    if os.path.exists(folder):
        shutil.rmtree(folder)
    for part in ("system", "constant"):
        shutil.copytree(os.path.join(tutorial, part), os.path.join(folder, part),
                        ignore=shutil.ignore_patterns("lattice"))
    for name, change in changes.items():
        path = os.path.join(folder, name)
        for step in (change if isinstance(change, list) else [change]):
            if callable(step):
                with open(path) as stream:
                    text = stream.read()
                with open(path, "w") as stream:
                    stream.write(step(text))
            else:
                for key, value in step.items():
                    set_entry(path, key, value)


def cpu_seconds(folder, tool):
    """The CPU time (user + system) the tool took on this run, or None if not recorded."""
    path = os.path.join(folder, CPU_TIMES)
    if not os.path.isfile(path):
        return None
    with open(path) as stream:
        return json.load(stream).get(tool)


def parallel_environment():
    """The tools' environment for mpirun: OpenMPI refuses root and more processes than cores
    unless told, and a test or validation run on a small machine (or in a container, as
    root) needs both."""
    env = tool_environment()
    env.update({"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
                "OMPI_MCA_rmaps_base_oversubscribe": "1"})
    return env


def run_tool(folder, tool, *arguments, processes=None):
    """Runs one tool on the case, writing log.<tool> and adding its CPU time to cpuTime.json
    (unlike the wall time, it hardly depends on what else the machine runs); a failure
    raises with the log from its first fatal error on (else its end). With `processes`, the
    tool runs under mpirun with -parallel (its CPU time is then mpirun's and its processes')."""
    log_path = os.path.join(folder, "log." + tool)
    command = [tool, "-case", folder] + list(arguments)
    env = tool_environment()
    if processes:
        command = ["mpirun", "-np", str(processes)] + command + ["-parallel"]
        env = parallel_environment()
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    with open(log_path, "w") as log:
        status = subprocess.call(command, stdout=log, stderr=subprocess.STDOUT, env=env)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    times_path = os.path.join(folder, CPU_TIMES)
    times = {}
    if os.path.isfile(times_path):
        with open(times_path) as stream:
            times = json.load(stream)
    times[tool] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    with open(times_path, "w") as stream:
        json.dump(times, stream, indent=1)
    if status != 0:
        # From the first fatal error on, else the last lines: under mpirun its own notices
        # (the abort's, a dozen lines) can push the processes' errors out of a fixed tail.
        with open(log_path) as log:
            lines = log.readlines()
        fatal = next((k for k, line in enumerate(lines) if "--> FATAL ERROR" in line), None)
        tail = "".join(lines[fatal:] if fatal is not None else lines[-15:])
        raise RuntimeError("%s failed on %s (exit code %d); end of %s:\n%s"
                           % (tool, folder, status, log_path, tail))


def _fingerprint(changes):
    def describe(change):
        if isinstance(change, list):
            return [describe(step) for step in change]
        return change.__name__ if callable(change) else change
    return {name: describe(change) for name, change in changes.items()}


def _tree_digest(base, parts, skip=()):
    """SHA-1 of the names and contents of the files under base/<part> for each part."""
    digest = hashlib.sha1()
    for part in parts:
        for root, folders, files in os.walk(os.path.join(base, part)):
            folders.sort()
            for name in sorted(set(files) - set(skip)):
                path = os.path.join(root, name)
                digest.update(os.path.relpath(path, base).encode())
                with open(path, "rb") as stream:
                    digest.update(stream.read())
    return digest.hexdigest()


def inputs_digest(tutorial):
    """SHA-1 of the tutorial's system/ and constant/ files (constant/lattice aside): an
    edited tutorial is solved again instead of reused."""
    return _tree_digest(tutorial, ("system", "constant"), skip=("lattice",))


def settings_digest(etc=os.path.join(PROJECT_DIR, "etc")):
    """SHA-1 of the setting sets a case may #includeEtc (etc/caseDicts): an edited set
    solves its users again."""
    return _tree_digest(etc, ("caseDicts",))


def tool_stamps(tools):
    """Path, size and modification time of each tool: a rebuilt solver is run again."""
    search_path = tool_environment()["PATH"]
    stamps = {}
    for tool in tools:
        found = shutil.which(tool, path=search_path)
        if found is None:
            raise FileNotFoundError("%s is not on PATH (%s): build the suite first" % (tool, search_path))
        info = os.stat(found)
        stamps[tool] = [found, info.st_size, info.st_mtime]
    return stamps


def run_case(tutorial, folder, changes, tools=("mpsGenerate", "mpsSolve"), reuse=True, processes=None):
    """Prepares and runs the case in `folder` unless a finished run of the same tutorial
    inputs, changes and tool binaries is there already (and `reuse`); returns the folder.
    With `processes`, mpsSolve runs on that many (mpirun, -parallel; the case's
    system/decomposeParDict set to as many subdomains)."""
    record = os.path.join(folder, "run.json")
    wanted = {"tutorial": os.path.abspath(tutorial), "inputs": inputs_digest(tutorial),
              "settings": settings_digest(), "changes": _fingerprint(changes), "tools": tool_stamps(tools)}
    if processes:
        wanted["processes"] = processes
        changes = dict(changes)
        decompose = {"numberOfSubdomains": str(processes)}
        name = "system/decomposeParDict"
        changes[name] = [changes[name], decompose] if name in changes else decompose
    if reuse and os.path.isfile(record):
        with open(record) as stream:
            if json.load(stream) == wanted:
                return folder
    prepare_case(tutorial, folder, changes)
    for tool in tools:
        run_tool(folder, tool, processes=processes if tool == "mpsSolve" else None)
    with open(record, "w") as stream:
        json.dump(wanted, stream, indent=1)
    return folder

"""The accuracy metrics of each tutorial, computed from a finished run's postProcessing
output: the validation scripts print and plot them, the study tabulates them, and the
tutorial tests assert on them, so all three measure the same thing.

Description
    damBreak(folder)      first-impact peaks P* at P1-P4 against Lobovsky et al.'s medians,
                          first rise at P1 against the measured run, RMS error of P*(t*)
                          at P1 over t* in [2, 7] (also after the low-pass below, of both
                          series), pressure noise at P1 (P* minus its
                          moving average over NOISE_WINDOW, RMS over NOISE_SPAN) beside
                          the same figure of the measured run.
    martinMoyce(folder)   surge front Z(T) against Martin & Moyce (1952), RMS error, and
                          how far the front ever falls back.
    hydrostatic(folder)   bed pressure against rho g (H - l0/2) (the first fluid layer's
                          depth) averaged over the second half of the run and the RMS of
                          its single samples' error there, the probes' pressure against
                          rho g (H - y), and the RMS probe speed.
    sloshing(folder)      period of the first-mode elevation (half the difference of the
                          gauges beside the two walls, smoothed), the largest pressure at
                          each wall sensor and when it happens, and the largest after a
                          moving average over SLOSHING_PRESSURE_WINDOW.
    damBreakObstacle(folder)
                          the MARIN dam break on a box: RMS of each gauge's depth against
                          the record over the run, the time each gauge gets wet against
                          the record's; at the box's sensors P1 and P3 the first rise
                          (per step), and the first-impact peak and the mean load after it
                          after the noise figure's low-pass, against the digitised
                          measurement.
    waveMaker(folder)     the piston wave maker: the wave height at each gauge (twice the
                          amplitude of the piston's frequency in the surface elevation,
                          fitted over the whole periods between the wave train's arrival
                          and the far end's reflection) against linear wave-maker theory.
    floatingBox(folder)   the floating box: its draft below the still-water level (the
                          surface particles' centres, where p = 0, from the gauges far
                          from the box) against the draft of its weight, the largest
                          speed, roll and the step-to-step scatter of the water's force,
                          and the heave period from the first crossings of the final
                          draft against two estimates, without and with an added mass.
    twoRoutes(frame, walls, span)
                          the sloshing tank moved as a frame (body force) and as walls:
                          RMS difference of their first-mode elevations over each forcing
                          period of `span` relative to the RMS of the elevation there, and
                          the periods of both responses.
    Case geometry (H, a, rho) is the tutorials' own: see their system/generateDict.

Usage
    m = caseMetrics.damBreak("/tmp/mps-runs/damBreak-l00.01-default")
    print(m["peaks"][1], m["riseError"], m["rmsP1"])
"""

import math
import os
import re

import metrics
import readers
import reference

G = 9.81

# Low-pass of the pressure-noise figure: a moving average over 0.1 in t* (17 ms at H = 0.3 m),
# longer than a single-step spike, shorter than the run-up after the impact; the RMS of
# P* minus it is taken over t* in [3, 5], after the first impact, before the returning wave.
NOISE_WINDOW = 0.1
NOISE_SPAN = (3.0, 5.0)
# First-impact peaks are searched over t* in [2, 4]; the RMS error of P1 over [2, 7].
PEAK_SPAN = (2.0, 4.0)
RMS_SPAN = (2.0, 7.0)

LOST_LIMIT = 0.05          # a run that loses more of its fluid particles is unstable

MARTIN_MOYCE_WIDTH = 0.1   # m, column width a of tutorials/damBreakMartinMoyce
HYDROSTATIC_DEPTH = 0.3    # m, still-water depth of tutorials/hydrostatic
HYDROSTATIC3D_DEPTH = 0.3  # m, of tutorials/hydrostatic3D
HYDROSTATIC_RHO = 1000.0
SLOSHING_SMOOTHING = 0.1  # s, against the wave gauges' one-particle jitter; the period is 1.3 s
# s, the wall pressure's low-pass (as the dam break's, 17 ms there): longer than single-step
# spikes, shorter than a wave's impact on the wall
SLOSHING_PRESSURE_WINDOW = 0.02


def stability(folder):
    """'ok', or 'unstable: lost N of M fluid particles' when the run lost more than
    LOST_LIMIT of them (its metrics then describe what is left, not the case)."""
    log = readers.read_solver_log(os.path.join(folder, "log.mpsSolve"))
    removed, fluid = log.get("removed", 0), log["fluidParticles"]
    if removed <= LOST_LIMIT * fluid:
        return "ok"
    return "unstable: lost %d of %d fluid particles" % (removed, fluid)


def case_l0(folder):
    """The particle spacing the run was generated with (constant/lattice)."""
    return readers.read_l0(os.path.join(folder, "constant", "lattice"))


def dry_as_zero(series):
    """A wall sensor with no fluid beside it (NaN) reads no pressure."""
    return [0.0 if math.isnan(p) else p for p in series]


def damBreak_series(folder):
    """(t*, [P* at P1..P4]) of a dam-break run."""
    t, pressures = readers.sampler_series(folder, "pressure", "p")
    scale = reference.LOBOVSKY_RHO * G * reference.LOBOVSKY_H
    time_scale = math.sqrt(G / reference.LOBOVSKY_H)
    return [tk * time_scale for tk in t], [[p / scale for p in series] for series in pressures]


def damBreak(folder):
    t, pressures = damBreak_series(folder)
    result = {"peaks": {}, "peakRatio": {}}
    for sensor, series in enumerate(pressures, 1):
        found = metrics.peak(t, series, *PEAK_SPAN)
        result["peaks"][sensor] = found[1] if found else math.nan
        result["peakRatio"][sensor] = result["peaks"][sensor] / reference.LOBOVSKY_PEAKS[sensor][0]
    p1 = dry_as_zero(pressures[0])
    rise = metrics.first_rise(t, p1, reference.LOBOVSKY_RISE_THRESHOLD)
    result["rise"] = rise if rise is not None else math.nan
    result["riseError"] = result["rise"] - reference.LOBOVSKY_FIRST_RISE
    t_ref, p_ref = readers.lobovsky_pressure(1)
    result["rmsP1"] = metrics.rms_error(t, p1, t_ref, p_ref, *RMS_SPAN)
    # The same after the noise figure's low-pass of both: how far the mean load is off.
    result["rmsP1Smoothed"] = metrics.rms_error(
        t, metrics.moving_average(t, p1, NOISE_WINDOW),
        t_ref, metrics.moving_average(t_ref, p_ref, NOISE_WINDOW), *RMS_SPAN)
    result["noiseP1"] = metrics.noise_rms(t, p1, NOISE_WINDOW, *NOISE_SPAN)
    result["measuredNoiseP1"] = damBreak_measured_noise()
    return result


# Times (s) of the spatial noise figure: the surge running up the far wall, the
# overturning jet, the plunging cavity.
SPATIAL_NOISE_TIMES = (0.3, 0.45, 0.6)


def damBreak_spatial_noise(folder):
    """{time: RMS of p_i minus its fluid neighbours' weighted mean, over interior fluid
    particles, in rho g H} at SPATIAL_NOISE_TIMES, from the tutorial's pressureNoise
    function object (post/SpatialNoise.hpp), for the times the run wrote."""
    t, (rms, _largest, _count) = readers.sampler_series(folder, "pressureNoise", "spatialNoise")
    scale = reference.LOBOVSKY_RHO * G * reference.LOBOVSKY_H
    return {at: rms[t.index(at)] / scale for at in SPATIAL_NOISE_TIMES if at in t}


def martinMoyce_series(folder):
    """(T, Z) of a column-collapse run: T = t sqrt(2g/a), Z = z/a."""
    t, (front, _height) = readers.sampler_series(folder, "front", "surgeFront")
    a = MARTIN_MOYCE_WIDTH
    return [tk * math.sqrt(2 * G / a) for tk in t], [z / a for z in front]


def martinMoyce(folder):
    T, Z = martinMoyce_series(folder)
    T_ref, Z_ref = readers.martin_moyce_front()
    return {"frontRms": metrics.rms_error(T, Z, T_ref, Z_ref),
            "retreat": metrics.largest_retreat(Z),
            "finalT": T[-1], "finalZ": Z[-1]}


def hydrostatic(folder, depth=HYDROSTATIC_DEPTH):
    """Still water `depth` deep (tutorials/hydrostatic, or hydrostatic3D with its depth)."""
    l0 = case_l0(folder)
    t_bed, (bed,) = readers.sampler_series(folder, "bed", "p")
    end = t_bed[-1]
    scale = HYDROSTATIC_RHO * G * depth
    expected_bed = HYDROSTATIC_RHO * G * (depth - l0 / 2)
    bed_mean = metrics.time_average(t_bed, bed, end / 2, end)
    t, pressures = readers.sampler_series(folder, "pressure", "p")
    heights = [y for _x, y, _z in readers.probe_locations(folder, "pressure", "p")]
    probe_errors = [(metrics.time_average(t, p, end / 2, end) - HYDROSTATIC_RHO * G * (depth - y))
                    / scale for p, y in zip(pressures, heights)]
    t_u, velocities = readers.sampler_series(folder, "pressure", "U")
    speeds = [math.sqrt(ux * ux + uy * uy + uz * uz)
              for series in velocities for tk, (ux, uy, uz) in zip(t_u, series) if tk >= end / 2]
    late = [(p - expected_bed) / scale for tk, p in zip(t_bed, bed) if tk >= end / 2]
    return {"bedError": (bed_mean - expected_bed) / scale,
            "bedRms": math.sqrt(sum(e * e for e in late) / len(late)),
            "bedHistory": (t_bed, [p / scale for p in bed]),
            "probeErrors": probe_errors,
            "speedRms": math.sqrt(sum(s * s for s in speeds) / len(speeds)),
            "speedScale": math.sqrt(G * depth)}


def waveMaker_geometry(folder):
    """(depth, length) of a waveMaker run from its system/generateDict: the water box's
    height as its lattice cells fill it (the cells whose centres lie inside), and the flume's
    length from the piston's mean position (x = 0) to the far wall."""
    with open(os.path.join(folder, "system", "generateDict")) as stream:
        text = stream.read()
    l0 = case_l0(folder)

    def upper(shape):
        match = re.search(r"\b%s\s*\{[^}]*?\bmax\s*\(([^)]*)\)" % shape, text)
        if not match:
            raise KeyError("%s/system/generateDict: no '%s' shape with a max" % (folder, shape))
        return [float(word) for word in match.group(1).split()]
    depth = math.floor(upper("water")[1] / l0 + 1e-9) * l0
    return depth, upper("flume")[0]


def waveMaker_window(x, period, ramp_time, run_end, depth, length):
    """The whole periods at gauge x with the steady wave train: from the ramp's end plus the
    travel at the group velocity and one more period (the front is spread over a few
    periods), to the return of the far end's reflection less one period, or the run's end."""
    cg = metrics.group_velocity(period, depth)
    start = ramp_time + x / cg + period
    end = min((2 * length - x) / cg - period, run_end)
    whole = math.floor((end - start) / period)
    return start, start + whole * period


def waveMaker_settings(folder):
    """(stroke S, period T, rampTime) of the run's piston, from its constant/mpsModels."""
    with open(os.path.join(folder, "constant", "mpsModels")) as stream:
        text = stream.read()

    def value(key):
        match = re.search(r"^\s*%s\s+([^;]+);" % key, text, re.MULTILINE)
        if not match:
            raise KeyError("%s/constant/mpsModels: no '%s' entry" % (folder, key))
        return match.group(1).strip()
    amplitude = float(value("amplitude").strip("()").split()[0])
    return 2 * amplitude, 2 * math.pi / float(value("omega")), float(value("rampTime"))


def waveMaker(folder):
    stroke, period, ramp_time = waveMaker_settings(folder)
    depth, length = waveMaker_geometry(folder)
    t, heights = readers.sampler_series(folder, "gauges", "height")
    gauges = [x for x, _y, _z in readers.probe_locations(folder, "gauges", "height")]
    expected = metrics.piston_height_ratio(period, depth) * stroke
    rows = []
    for x, series in zip(gauges, heights):
        start, end = waveMaker_window(x, period, ramp_time, t[-1], depth, length)
        height = 2 * metrics.harmonic_amplitude(t, series, period, start, end)
        rows.append({"x": x, "window": (start, end), "height": height,
                     "error": height / expected - 1})
    return {"stroke": stroke, "period": period, "expected": expected, "gauges": rows, "depth": depth,
            "series": (t, heights), "kh": metrics.wave_number(period, depth) * depth}


FLOATING_BOX = {"width": 0.2, "height": 0.09, "density": 500.0}  # tutorials/floatingBox


def floatingBox(folder, settle=1.5):
    """`settle`: the time after which the box is taken to be at rest (the mean draft)."""
    box = FLOATING_BOX
    l0 = case_l0(folder)
    state = readers.rigid_body_state(folder, "bodies", "box")
    t = state["t"]
    bottom = [c[1] - box["height"] / 2 for c in state["centre"]]
    t_g, heights = readers.sampler_series(folder, "gauges", "height")
    # The p = 0 level: the gauges read the top particles' tops, l0/2 above their centres.
    level = [sum(h[k] for h in heights) / len(heights) - l0 / 2 for k in range(len(t_g))]
    # The gauges write every few steps: the body's rows before their first take its level.
    level_at = [metrics.interpolate(t_g, level, min(max(tk, t_g[0]), t_g[-1])) for tk in t]
    draft = [lv - b for lv, b in zip(level_at, bottom)]
    expected = box["density"] / HYDROSTATIC_RHO * box["height"]
    late = [d for tk, d in zip(t, draft) if tk >= settle]
    final = sum(late) / len(late)
    # Heave period: the mean spacing of the crossings of the final draft, twice.
    crossings = []
    for k in range(1, len(t)):
        a, b = draft[k - 1] - final, draft[k] - final
        if a * b < 0:
            crossings.append(t[k - 1] + (t[k] - t[k - 1]) * (-a) / (b - a))
    # Only a box that heaves (by more than a tenth of a spacing) has a period.
    heaves = max(abs(d - final) for d in draft) > 0.1 * l0
    period = (2 * (crossings[min(3, len(crossings) - 1)] - crossings[0]) / min(3, len(crossings) - 1)
              if heaves and len(crossings) >= 2 else math.nan)
    mass = box["density"] * box["width"] * box["height"]
    stiffness = HYDROSTATIC_RHO * G * box["width"]
    added = HYDROSTATIC_RHO * math.pi * box["width"] ** 2 / 8  # half a circle of the beam's diameter
    forces = [f[1] for f in state["force"]]
    jumps = [b - a for a, b in zip(forces, forces[1:])]
    return {"t": t, "draft": draft, "expected": expected, "finalDraft": final,
            "finalError": final / expected - 1,
            "maxSpeed": max(math.hypot(u[0], u[1]) for u in state["U"]),
            "maxSpeedLate": max(math.hypot(u[0], u[1]) for tk, u in zip(t, state["U"]) if tk >= settle),
            "maxRoll": max(abs(r[2]) for r in state["rotation"]),
            "forceScatter": math.sqrt(sum(j * j for j in jumps) / len(jumps)) / (mass * G),
            "period": period, "periodWithoutAddedMass": 2 * math.pi * math.sqrt(mass / stiffness),
            "periodWithAddedMass": 2 * math.pi * math.sqrt((mass + added) / stiffness),
            "speedScale": math.sqrt(G * box["height"])}


def sloshing_mode(folder):
    """(t, first-mode elevation): half the difference of the gauges beside the left and
    right walls (the first mode is antisymmetric, the second symmetric), moving average over
    SLOSHING_SMOOTHING against the gauges' one-particle jitter."""
    t, heights = readers.sampler_series(folder, "gauges", "height")
    difference = [(left - right) / 2 for left, right in zip(heights[0], heights[-1])]
    return t, metrics.moving_average(t, difference, SLOSHING_SMOOTHING)


def sloshing(folder, skip=0.0):
    """`skip`: the start-up time left out of the period (the forced response settles)."""
    t, mode = sloshing_mode(folder)
    kept = [(tk, h) for tk, h in zip(t, mode) if tk >= skip]
    elevation = [k[1] for k in kept]
    # Crossings count only after the mode has been half a standard deviation below its mean.
    period = metrics.mean_period([k[0] for k in kept], elevation,
                                 band=0.5 * metrics.standard_deviation(elevation))
    t_p, pressures = readers.sampler_series(folder, "pressure", "p")
    maxima, smoothed_maxima = [], []
    for series in pressures:
        found = metrics.peak(t_p, series, -math.inf, math.inf)
        maxima.append(found if found else (math.nan, math.nan))
        smooth = metrics.moving_average(t_p, dry_as_zero(series), SLOSHING_PRESSURE_WINDOW)
        smoothed_maxima.append(metrics.peak(t_p, smooth, -math.inf, math.inf))
    return {"period": period if period is not None else math.nan,
            "mode": (t, mode), "elevation": readers.sampler_series(folder, "gauges", "height"),
            "pressure": (t_p, pressures), "maxima": maxima, "smoothedMaxima": smoothed_maxima}


def twoRoutes(frame, walls, period, span):
    """`frame`, `walls`: the two runs' folders; `period`: the forcing's; `span`: (start, end)."""
    t_a, a = sloshing_mode(frame)
    t_b, b = sloshing_mode(walls)
    windows = []
    start = span[0]
    while start + period <= min(span[1], t_a[-1], t_b[-1]) + 1e-9:
        times = [t for t in t_a if start <= t < start + period]
        ya = [metrics.interpolate(t_a, a, t) for t in times]
        yb = [metrics.interpolate(t_b, b, t) for t in times]
        rms = math.sqrt(sum(y * y for y in ya) / len(ya))
        difference = math.sqrt(sum((p - q) ** 2 for p, q in zip(ya, yb)) / len(ya))
        windows.append((start, difference / rms, max(abs(y) for y in ya), max(abs(y) for y in yb)))
        start += period
    return {"windows": windows, "frame": sloshing(frame, skip=2 * period),
            "walls": sloshing(walls, skip=2 * period), "modes": ((t_a, a), (t_b, b))}


def damBreak_measured_noise():
    """The noise figure of the measured run at P1, the floor a simulation can be held to."""
    t_ref, p_ref = readers.lobovsky_pressure(1)
    return metrics.noise_rms(t_ref, p_ref, NOISE_WINDOW, *NOISE_SPAN)


# tutorials/damBreakObstacle3D. A gauge is wet once its depth passes 2 cm: above the
# record's dry readings (under 3 mm), below the one particle layer (about l0) a simulated
# gauge first reads at the spacings the tutorial runs.
OBSTACLE_WET_DEPTH = 0.02
OBSTACLE_RHO = 998.0              # kg/m3, the tutorial's constant/physicalProperties
OBSTACLE_RISE = 0.1               # P*, the first rise at the box's sensors
OBSTACLE_PEAK_SPAN = (1.4, 3.0)   # t*: the first impact on the box (measured at 1.7 to 1.9)
OBSTACLE_LOAD_SPAN = (3.0, 8.0)   # t*: the run-up load after it


def damBreakObstacle_gauges(folder):
    """(t, [depth at H1..H4]) of a run."""
    return readers.sampler_series(folder, "gauges", "height")


def damBreakObstacle_pressure(folder):
    """(t*, {probe location: P* series}) of a run's `pressure` probes, t* = t sqrt(g/H),
    P* = p/(rho g H), a dry sensor reading 0."""
    t, pressures = readers.sampler_series(folder, "pressure", "p")
    scale = OBSTACLE_RHO * G * reference.MARIN_H
    time_scale = math.sqrt(G / reference.MARIN_H)
    locations = readers.probe_locations(folder, "pressure", "p")
    return ([tk * time_scale for tk in t],
            {where: [p / scale for p in dry_as_zero(series)]
             for where, series in zip(locations, pressures)})


def marin_sensor(location):
    """The experiment's sensor (1 or 3) at a probe's (x, y, z), or None: the measured ones
    are on the box's face towards the water, on the centre line."""
    for sensor, height in reference.MARIN_SENSOR_HEIGHTS.items():
        if all(abs(a - b) < 1e-9 for a, b in zip(location, (reference.MARIN_BOX[1][0], height, 0.5))):
            return sensor
    return None


def _pressure_figures(t, p, end):
    """First rise, first-impact peak and mean load up to t* = `end` (the run's end, so that
    a short run and the record are averaged over the same span; nan before the span)."""
    smooth = metrics.moving_average(t, p, NOISE_WINDOW)
    rise = metrics.first_rise(t, p, OBSTACLE_RISE)
    found = metrics.peak(t, smooth, *OBSTACLE_PEAK_SPAN)
    start, stop = OBSTACLE_LOAD_SPAN[0], min(OBSTACLE_LOAD_SPAN[1], end)
    return {"rise": rise if rise is not None else math.nan,
            "peak": found[1] if found else math.nan,
            "load": metrics.time_average(t, smooth, start, stop) if stop > start else math.nan}


def damBreakObstacle(folder):
    t, depths = damBreakObstacle_gauges(folder)
    t_ref, measured = readers.marin_wave_gauges()
    result = {"rms": {}, "wet": {}, "measuredWet": {}, "pressure": {}, "measuredPressure": {}}
    for gauge, depth in enumerate(depths, 1):
        result["rms"][gauge] = metrics.rms_error(t, depth, t_ref, measured[gauge], 0.0, t[-1])
        for key, (times, series) in (("wet", (t, depth)), ("measuredWet", (t_ref, measured[gauge]))):
            wet = metrics.first_rise(times, series, OBSTACLE_WET_DEPTH)
            result[key][gauge] = wet if wet is not None else math.nan
    result["initialDepthH4"] = depths[3][0]
    result["end"] = t[-1]
    t_star, pressures = damBreakObstacle_pressure(folder)
    at_sensors = {marin_sensor(where): p for where, p in pressures.items()}
    for sensor in reference.MARIN_SENSOR_HEIGHTS:
        if sensor not in at_sensors:
            raise KeyError("%s: no pressure probe at P%d (x = %g m, y = %g m, z = 0.5 m)" % (
                folder, sensor, reference.MARIN_BOX[1][0], reference.MARIN_SENSOR_HEIGHTS[sensor]))
        result["pressure"][sensor] = _pressure_figures(t_star, at_sensors[sensor], t_star[-1])
        t_ref, p_ref = readers.kleefsman_pressure(sensor)
        result["measuredPressure"][sensor] = _pressure_figures(t_ref, p_ref, t_star[-1])
    return result


"""Published summary figures the validation compares against, with their sources.
Measured time series are read from etc/data (readers.py; etc/data/README.md gives their sources)."""

# Lobovsky, Botia-Vera, Castellana, Mas-Soler, Souto-Iglesias (2014), J. Fluids Struct. 48,
# table 2: first-impact peak P* = p/(rho g H) over 100 repetitions, H = 300 mm:
# sensor -> (median, 2.5 % quantile, 97.5 % quantile).
LOBOVSKY_PEAKS = {
    1: (3.12, 2.56, 4.46),
    2: (1.96, 1.82, 2.16),
    3: (1.49, 1.36, 1.69),
    4: (1.03, 0.82, 1.24),
}

# Sensor heights above the bed on the downstream wall (x = 1.610 m), in metres.
LOBOVSKY_SENSOR_HEIGHTS = {1: 0.003, 2: 0.015, 3: 0.030, 4: 0.080}

# First rise (P* > 0.1) at sensor 1 in the shipped run, as t* = t sqrt(g/H).
LOBOVSKY_FIRST_RISE = 2.444
LOBOVSKY_RISE_THRESHOLD = 0.1

LOBOVSKY_H = 0.3       # m, initial column height
LOBOVSKY_RHO = 997.0   # kg/m3, as the paper's statistics use

# MARIN dam break with a box on the bed (Kleefsman et al. 2005, SPHERIC test 2; sources in
# etc/data/README.md), in tutorials/damBreakObstacle3D's axes: x along the tank from the
# wall away from the water, y up, z across the 1 m wide tank.
MARIN_TANK = (3.22, 1.0, 1.0)   # m, the tank's inner length, height and width
MARIN_H = 0.55                  # m, initial column height
MARIN_COLUMN_X = 1.992          # m, the column's face towards the box (it ends at x = 3.22 m)
MARIN_GAUGE_X = {1: 0.496, 2: 0.992, 3: 1.488, 4: 2.638}   # m, on the centre line z = 0.5 m
MARIN_BOX = ((0.6635, 0.0, 0.2985), (0.8245, 0.161, 0.7015))   # m, lower and upper corner
MARIN_SENSOR_HEIGHTS = {1: 0.021, 3: 0.101}   # m above the bed, face towards the water

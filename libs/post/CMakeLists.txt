# Probes, wave gauges, free-surface outline and surge front: samplers that run inside
# mpsSolve as function objects and afterwards over time folders (mpsProbes, mpsFreeSurface).
mps_add_library(mpsPost mpsNumerics mpsCore)

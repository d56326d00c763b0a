"""Studies over many runs: convergence references and benchmarks, stability stress
tests, sweeps and the optimiser over process pools or Dask, and the pneumatic calibration.
Nothing in the earlier stages imports from here.
"""

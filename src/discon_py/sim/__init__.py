"""The built-in floating-turbine simulator: the closed loop over the plant (:mod:`discon_py.plant`), wind, time series."""

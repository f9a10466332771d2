"""The built-in floating-turbine simulator: plant, wind, closed loop, time series."""

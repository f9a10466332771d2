"""Controller design for a turbine: inputs derived by stated rules (:mod:`.rules`), the rest chosen by an
optimizer (:mod:`.optimizer`) on the built-in simulator against a declared objective (:mod:`.objective`,
weighted by the site's wind distribution as ``discon-py dlc`` weighs it, :mod:`discon_py.dlc.wind_distribution`); ``discon-py init`` (:mod:`.command`) runs the lot
after ``discon-py identify``."""

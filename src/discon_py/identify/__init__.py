"""A plant from an OpenFAST floating model (``discon-py identify``).

:mod:`.deck_properties` reads what the deck states (masses, inertias, geometry, the tower's mode, WAMIT's
matrices, drag, the sea state); :mod:`.experiments` runs the short OpenFAST experiments on the model itself
(the platform held at offsets, free decays, line perturbations), each cached under a key of everything that
changes its result; :mod:`.fits` turns their outputs into numbers with a residual; :mod:`.plant_file` writes
the turbine and platform sections with every number's provenance.
"""

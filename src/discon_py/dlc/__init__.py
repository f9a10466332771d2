"""The whole-range evaluation ``discon-py dlc``: controllers flown in OpenFAST over the wind range, like
IEC 61400-1 DLC 1.1 (power production in normal turbulence), and the report that weighs them by the site's
wind distribution.

* :mod:`.wind_distribution`: the site's Weibull/Rayleigh distribution, the speed bins' weights, the annual
  energy and the lifetime damage-equivalent loads;
* :mod:`.statistics`: one case's statistics and DELs from its OpenFAST output (pCrunch);
* :mod:`.cases`: the controllers, the grid of (controller, speed, seed) cases and their OpenFAST runs on the
  study's executors;
* :mod:`.report`: per-bin and over-the-range figures, the ratios to the reference, the verdict against the
  targets, ``dlc.md``, ``dlc.json`` and the per-speed figures;
* :mod:`.command`: the command line.
"""

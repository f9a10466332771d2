"""OpenFAST in the loop: fly discon_py (or ROSCO) in an OpenFAST model.

One concept per module:

| module | what it is |
| --- | --- |
| :mod:`.discovery` | finding the OpenFAST and TurbSim executables ($OPENFAST, $TURBSIM, PATH) |
| :mod:`.rosco_files` | ROSCO's own ``libdiscon.so`` and example models from the installed ``rosco`` package |
| :mod:`.controllers` | what flies: the discon_py library with a parameter file, or ROSCO's library with a DISCON.IN |
| :mod:`.initial_conditions` | initial blade pitch, rotor speed, platform pitch and surge near the operating point |
| :mod:`.deck` | copying a model deck into a case folder with the controller, wind, TMax and outputs set |
| :mod:`.turbsim` | TurbSim input files for IEC turbulence, running TurbSim, the cache of .bts files |
| :mod:`.result_cache` | the one cache of OpenFAST and TurbSim results, keyed on a hash of all that changes them |
| :mod:`.run` | running OpenFAST with a progress indication; failures with the first error line |
| :mod:`.output` | reading .out/.outb into named arrays with units; the study's time-series columns |
| :mod:`.figure` | the case's time-series figure |
| :mod:`.case` | one case end to end: deck, run, output, the study's metrics, the case's files |
| :mod:`.command` | the ``discon-py openfast`` command (:func:`cli_openfast`) |

openfast-io (the OpenFAST team's readers and writers) is an optional
dependency: ``pip install 'discon_py[openfast]'``.
"""
from __future__ import annotations


def cli_openfast(argv: list[str] | None = None) -> int:
    """Run the ``discon-py openfast`` command with ``argv`` (see :mod:`.command`)."""
    from .command import cli_openfast as run
    return run(argv)


__all__ = ["cli_openfast"]

"""Build hook: `pip install` builds the DISCON shared library into the package.

Everything else about the package is declared in pyproject.toml.  For a
regular (non-editable) install, build_py compiles the C sources in discon_py/discon/csrc/ with
cffi into discon_py/lib/libdiscon_py.so inside the wheel, linking in the
record map compiled ahead of time by Numba (discon_py.discon.compiled_step, which is
why numba is a build requirement); the C sources ship as package data.  pip builds in a temporary, isolated environment
whose Python is not the one that will run the library, so no Python is
recorded: the library starts the Python of the environment it is installed
in, found from its own location (see discon_py.discon.build).

Editable installs (`pip install -e .`) leave the library to `discon-py build`
(`make lib`), which records the environment's Python.
"""
import sys
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

HERE = Path(__file__).resolve().parent


class BuildPyWithLibrary(build_py):
    def run(self):
        super().run()
        if getattr(self, "editable_mode", False):
            print("discon_py: editable install: build the DISCON library with `discon-py build` (make lib)")
            return
        package = Path(self.build_lib) / "discon_py"
        sys.path.insert(0, str(HERE / "src"))
        try:
            from discon_py.discon.build import build_library
        finally:
            sys.path.pop(0)
        path = build_library(verbose=bool(self.verbose), force=True, target=package / "lib" / "libdiscon_py.so",
                             python="")
        print(f"discon_py: built {path}")


class BinaryDistribution(Distribution):
    """The wheel carries a shared library: tag it for this platform and Python."""

    def has_ext_modules(self):
        return True


setup(cmdclass={"build_py": BuildPyWithLibrary}, distclass=BinaryDistribution)

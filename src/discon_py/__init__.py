"""discon_py: a real-time floating offshore wind turbine controller.

The per-step law is compiled with Numba; the same law runs behind a Bladed
``DISCON`` shared library for OpenFAST.  See README.md.
"""
__version__ = "0.1.0"

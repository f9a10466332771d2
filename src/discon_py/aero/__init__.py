"""Rotor aerodynamics: the Cp/Ct/Cq performance table and its smooth surfaces."""

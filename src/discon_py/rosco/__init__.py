"""ROSCO compatibility: reading DISCON.IN files and converting them to discon_py parameters."""

"""sphcli: Smoothed Particle Hydrodynamics from the command line."""

__version__ = "0.1.0"

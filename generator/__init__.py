"""strapcal: calibration of strapdown inertial measurement units on a rate table."""

__version__ = "0.1.0"

"""The simulation stage: raw files (or in-memory data) in the device's own format from a
truth file — the true device and stand — through the same kinematics and channel model
the calibration uses. It hands on data the readers and the fit accept as measured.
"""

"""The canonical strict-formula calibration (canonical.md): its positions, the formulas,
and their errors propagated through the H matrices.
"""

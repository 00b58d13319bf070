"""The render stage: from a results file alone (never recomputing a number) the
calibration protocol and the documentation sections as Typst and PDF, their figures,
languages and PAdES signatures.
"""

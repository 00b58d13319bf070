"""The analysis stage: beside the regression, the canonical strict-formula method, the
noise curves, the error budget by the method of variations, the stand requirements and
the Monte Carlo check. `pipeline` runs fit and analysis into one Results.
"""

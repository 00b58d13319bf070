"""The fit stage: one streaming pass over the raw data collects every position's
samples; the regression fits each channel's K row (degree chosen by cross-validation)
and assembles the results-file sections of the fits, the header and the verdict.
"""

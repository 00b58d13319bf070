"""The error budget by the method of variations (eq. 10–15) and its results-file section."""

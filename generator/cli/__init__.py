"""The command line: one sub-command per job, each a thin shell over the stages below.
It reads arguments and files, calls one stage's API, and prints one line per result
or one paragraph per error (exit 1).
"""

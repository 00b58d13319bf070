"""Monte Carlo check of the printed errors (SPEC §6): many simulated calibrations.

Each run simulates the whole plan from the truth with the truth's noise and with
stand errors drawn from the service file's accuracies under its stand-error model
(strapcal.service.stand_model: a common offset per run, an independent error per
position, or both), then calibrates it as `strapcal calibrate` does
(`strapcal.analysis.pipeline.calibrate`, the budget section left out): both
methods' values and the σ the results file prints — `physical-parameter/@sigma`
and the canonical `sigma-total` — come from that run's own results. Per channel ×
parameter the spread of the errors over the runs is set against the RMS of the
printed σ, the mean error against it (bias/σ), and the share of runs whose truth
lies within their own printed 3σ is counted; a parameter fails when spread/σ leaves
the χ² band for the run count or |bias|/σ exceeds its limit (`report`).

The degree of each channel is fixed for all runs (as given, or as a probe
calibration chose), so every run estimates the same model. Runs are independent:
run k takes its seeds from `SeedSequence(seed).spawn(runs)[k]`, so the report does
not depend on how many processes share the work.

Modules: `runs` (the context, the seeds and stand draws, one run's results),
`parallel` (the runs over processes) and `report` (`run_montecarlo`).
"""

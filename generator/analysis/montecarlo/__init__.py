"""Monte Carlo check of the predicted errors (SPEC §6): many simulated calibrations.

Each run simulates the whole plan from the truth with the truth's noise and with
stand errors drawn from the service file's `StandAccuracy` (1σ normal, one draw
per run, common to all positions), then calibrates it both ways on the same
samples: the regression (`strapcal.simulate.inmemory.fit_in_memory`, physical view of the
linear part of K) and the canonical strict formulas on the run's position means
and realised rates. Per channel × parameter the spread of the estimates over the
runs is set against the σ one calibration predicts:

* regression: σ_noise from the LS covariance (delta method) ⊕ σ_stand propagated
  through the estimator (`strapcal.analysis.regression_errors`);
* canonical: σ_total of `strapcal.analysis.canonical.errors` (eq. 16), with the table-angle
  errors "common", as they are drawn here.

The prediction is the one run 0 reports (a calibration reports its own σ, so run 0
stands for "the σ the tool would print"). The degree of each channel is fixed
for all runs at the degree run 0 chose, so every run estimates the same model.

Runs are independent: run k takes its seeds from `SeedSequence(seed).spawn(runs)[k]`,
so the report does not depend on how many processes share the work.

Modules: `runs` (the context, the seeds and stand draws, one run's estimates),
`parallel` (the runs over processes), `prediction` (the σ run 0 predicts) and
`report` (`run_montecarlo`: the spread over the runs against the prediction).
"""

"""The calibration protocol: results → tables and figures → Typst → PDF, and its signing."""

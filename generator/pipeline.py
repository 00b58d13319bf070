"""The calibration run: service file and raw data in, one results file out.

service file → readers → one streaming pass (collect) → regression fit →
physical view, apply model → canonical method and noise → error budget →
Results → results file. Renderers and emitters start from the file.
"""

from __future__ import annotations

from pathlib import Path

from . import results as R
from .analysis import canonical_section, noise_curve, noise_section, run_canonical
from .budget_section import budget_section
from .collect import collect
from .fit import fit_channels, specs_from_service
from .loader import load_service_file
from .progress import Progress
from .readers import ServiceRawData, read_data
from .results_build import apply_model, channel_fit, header, quality, verdict
from .results_write import write_results
from .service import ServiceFile

RESULTS_NAME = "results.xml"


def _test_date(raw: ServiceRawData) -> str | None:
    """The date of test where the data records one (a block header field 'date')."""
    for fields in raw.headers.values():
        for key, value in fields.items():
            if key.lower() == "date" and value.strip():
                return value.strip()
    return None


def calibrate(service: ServiceFile, raw: ServiceRawData, quiet: bool = True) -> R.Results:
    """Fit, analyse and assemble the results of one calibration run (in memory)."""
    specs = specs_from_service(service)
    data = collect(service, raw, specs, quiet)
    bar = Progress("fitting", 3, quiet)
    fits = fit_channels(data.accumulator, specs, service.model.cv_folds, service.path)
    bar.step()
    chans = [channel_fit(service.device.channel(f.channel), f) for f in fits]
    model = apply_model(service, fits)
    curve = noise_curve(service, data)
    canon, canon_err = run_canonical(service, data, curve)
    bar.step()
    kinematics = "instantaneous"
    results = R.Results(
        header=header(service, raw.file_sha256, kinematics, _test_date(raw)),
        quality=quality(data.quality), fits=tuple(chans), apply_model=model,
        verdict=verdict(chans), canonical=canonical_section(service, canon, canon_err),
        noise=noise_section(service, curve),
        budget=budget_section(service, fits, chans, curve, canon_err,
                              data.mean_temperature),
    )
    bar.step()
    return results


def calibrate_to_file(service_path: str, data_dir: str, out_dir: str,
                      quiet: bool = False) -> Path:
    """Run `calibrate` and write `out_dir`/results.xml atomically; returns its path."""
    service = load_service_file(service_path)
    raw = read_data(service, data_dir)
    results = calibrate(service, raw, quiet)
    path = Path(out_dir) / RESULTS_NAME
    path.parent.mkdir(parents=True, exist_ok=True)
    write_results(results, path)
    return path

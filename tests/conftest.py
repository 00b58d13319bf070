"""Shared fixtures: the bundled examples, simulated once per test session, and the
archive tests' PostgreSQL cluster (one per session).

Under pytest-xdist a session is one worker: session fixtures are built once per worker,
in that worker's own base temporary folder, so no two workers write the same path.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from archive_backends import postgres_server  # noqa: F401  (one cluster per session)

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"


@pytest.fixture(scope="session")
def simulated(tmp_path_factory):
    """example name → raw-data folder simulated from its truth (seed 1)."""
    from strapcal.service.loader import load_service_file
    from strapcal.simulate.files import simulate
    from strapcal.simulate.truth import load_truth

    cache: dict[str, Path] = {}

    def get(example: str) -> Path:
        if example not in cache:
            sf = load_service_file(str(EXAMPLES / example / "service.xml"))
            truth = load_truth(str(EXAMPLES / example / "truth.xml"), sf)
            out = tmp_path_factory.mktemp(f"data-{example}")
            simulate(sf, truth, out, seed=1)
            cache[example] = out
        return cache[example]

    return get

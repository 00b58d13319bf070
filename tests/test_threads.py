"""The results file's bytes do not depend on the BLAS thread count (strapcal.threads).

OpenBLAS splits a product differently per thread count, which changed the last digits
of bdus-v's covariances. The caller here imports NumPy first with two BLAS threads, as a
library user would; calibrate must still give the shipped bytes (made with one)."""

from __future__ import annotations

import os
import subprocess
import sys

from conftest import EXAMPLES

SCRIPT = """
import sys, numpy, threadpoolctl
pools = [p["num_threads"] for p in threadpoolctl.threadpool_info() if p["user_api"] == "blas"]
assert max(pools) == 2, pools  # the caller's pool really has two threads
from strapcal import calibrate, load_service_file, read_data, write_results
folder = sys.argv[1]
service = load_service_file(folder + "/service.xml")
write_results(calibrate(service, read_data(service, folder + "/data")), sys.argv[2])
"""


def test_results_do_not_depend_on_the_blas_threads(tmp_path) -> None:
    folder = EXAMPLES / "bdus-v"
    env = {k: v for k, v in os.environ.items() if k != "SOURCE_DATE_EPOCH"}
    env.update(OPENBLAS_NUM_THREADS="2", OMP_NUM_THREADS="2")
    out = tmp_path / "results.xml"
    subprocess.run(
        [sys.executable, "-c", SCRIPT, str(folder), str(out)], env=env, check=True, timeout=600
    )
    assert out.read_bytes() == (folder / "results.xml").read_bytes()

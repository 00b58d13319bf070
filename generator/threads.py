"""One BLAS thread for every result strapcal writes.

OpenBLAS splits a matrix product differently for each thread count, so the last
digits of a covariance, and with them the bytes of a results file, would depend on
the machine's cores. strapcal's products are small (tens of unknowns): one thread
costs nothing and makes the same inputs give the same bytes on every machine.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator

_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def pin_environment() -> None:
    """Ask for one BLAS thread before NumPy loads (it reads these once, at import)."""
    for name in _VARIABLES:
        os.environ[name] = "1"


@contextlib.contextmanager
def one_blas_thread() -> Iterator[None]:
    """Run the block with one BLAS thread, also when NumPy was imported first
    (a library caller) and its pool already has more."""
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1, user_api="blas"):
        yield

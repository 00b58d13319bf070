"""One BLAS thread for every result strapcal writes, and what else the bytes depend on.

OpenBLAS splits a matrix product differently for each thread count, so the last
digits of a covariance, and with them the bytes of a results file, would depend on
the machine's cores. strapcal's products are small (tens of unknowns): one thread
costs nothing and makes the same inputs give the same bytes whatever the core count.

The kernel OpenBLAS picks for the processor (Haswell, SkylakeX, …) and NumPy's SIMD
paths still round differently: the same inputs give the same bytes on one numeric
platform (`numeric_platform`), and on another the numbers agree to their last digits
(≤ 1e-9 of their scale on the examples; tests/test_examples_data.py).
"""

from __future__ import annotations

import contextlib
import importlib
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


def numeric_platform() -> dict[str, str]:
    """What, besides the inputs, the last digits of a result depend on: the NumPy and
    SciPy versions, each BLAS library loaded (version and the kernel chosen for this
    processor) and the SIMD targets NumPy dispatches to here."""
    import numpy as np
    import scipy
    import scipy.linalg  # noqa: F401  (loads SciPy's own BLAS)
    from threadpoolctl import threadpool_info

    try:
        umath = importlib.import_module("numpy._core._multiarray_umath")
    except ImportError:  # NumPy < 2
        umath = importlib.import_module("numpy.core._multiarray_umath")

    blas = sorted(
        f"{i.get('internal_api')} {i.get('version')} {i.get('architecture')}"
        for i in threadpool_info()
        if i.get("user_api") == "blas"
    )
    return {
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "blas": "; ".join(blas),
        "simd": " ".join(t for t in umath.__cpu_dispatch__ if umath.__cpu_features__.get(t)),
    }

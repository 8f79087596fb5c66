"""Thread counts that change results: numpy's BLAS.

OpenBLAS splits a least-squares solve (``np.linalg.lstsq``: the ARX fit, the NARX's linear
start) across its threads, and the sums then differ in the last bits with the thread count
(measured on a 59,000-sample lap: other metrics in the last digits with 1 and with 2 threads).
Its default is the machine's cores, and a Dask worker starts with 1 (its nanny sets
``OPENBLAS_NUM_THREADS=1``), so the same training gave other bits on the local pool and on Dask.
`blas_threads(n)` pins it for a block: the same data, options and seed give the same bits on
any machine and executor. Torch's own threads are pinned by the training (``n_threads``).
"""

from __future__ import annotations

import contextlib
import ctypes
from functools import lru_cache

# setter / getter names of the OpenBLAS builds numpy ships (scipy-openblas, 64-bit ints) and of plain ones
_NAMES = (("scipy_openblas_set_num_threads64_", "scipy_openblas_get_num_threads64_"),
          ("openblas_set_num_threads64_", "openblas_get_num_threads64_"),
          ("openblas_set_num_threads", "openblas_get_num_threads"))


@lru_cache(maxsize=1)
def _openblas():
    """(set, get) of the OpenBLAS loaded by numpy, or None (another BLAS: nothing to pin)."""
    import numpy  # noqa: F401  (loads its BLAS)

    try:
        with open("/proc/self/maps") as maps:
            paths = sorted({line.split()[-1] for line in maps if "openblas" in line.lower() and "/" in line})
    except OSError:
        return None
    for path in paths:
        try:
            lib = ctypes.CDLL(path)
        except OSError:
            continue
        for set_name, get_name in _NAMES:
            if hasattr(lib, set_name) and hasattr(lib, get_name):
                setter, getter = getattr(lib, set_name), getattr(lib, get_name)
                setter.argtypes, setter.restype, getter.restype = [ctypes.c_int], None, ctypes.c_int
                return setter, getter
    return None


def blas_threads_available() -> bool:
    """Whether `blas_threads` can pin numpy's BLAS here (an OpenBLAS build)."""
    return _openblas() is not None


@contextlib.contextmanager
def blas_threads(n: int):
    """numpy's BLAS on `n` threads inside the block (no-op where numpy uses another BLAS)."""
    lib = _openblas()
    if lib is None:
        yield
        return
    setter, getter = lib
    before = getter()
    setter(int(n))
    try:
        yield
    finally:
        setter(before)

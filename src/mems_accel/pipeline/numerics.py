"""The environment that makes a build's floating-point results the same on every machine.

NumPy and OpenBLAS pick their kernels from the CPU they find: with AVX-512, NumPy's float64
``sin``, ``cos``, ``exp`` and ``log`` and OpenBLAS's small matrix products round differently
in the last bit, and a trajectory drawn from them moves a pixel.  Every job of the workflow runs
with the kernels fixed to ones all x86-64 machines of the last decade have (NumPy's baseline
loops, OpenBLAS's Haswell kernels) and with one BLAS thread, so that summation order does not
depend on the core count either.  A machine without AVX2 cannot run the Haswell kernels.
"""

import platform

_X86 = {
    "NPY_DISABLE_CPU_FEATURES": "X86_V3 X86_V4 AVX512_ICL AVX512_SPR",
    "OPENBLAS_CORETYPE": "Haswell",
}


def environment(machine=None):
    """Variables to set before NumPy is imported, for this machine (``platform.machine()``)."""
    machine = machine or platform.machine()
    fixed = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}
    return {**fixed, **(_X86 if machine in ("x86_64", "AMD64") else {})}

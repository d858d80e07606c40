"""Which BLAS kernel a Python peer of a benchmark ran, for its JSON output (bench/peer_process.h
prints it). This machine sets OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE, which make OpenBLAS (and
so Debian's NumPy, SciPy and PyTorch) pick a slower kernel; the benchmarks unset both for the
peer alone, and this records what OpenBLAS chose then (Debian's python3-threadpoolctl)."""
import os


def blas_info():
    """A list of {"api", "version", "architecture", "threads", "library"}, one per BLAS/OpenMP
    library loaded now, plus the two variables as the peer saw them."""
    try:
        from threadpoolctl import threadpool_info
    except ImportError:
        return {"error": "threadpoolctl is not installed (apt-get install python3-threadpoolctl)"}
    libraries = [
        {
            "api": d.get("internal_api"),
            "version": d.get("version"),
            "architecture": d.get("architecture"),
            "threads": d.get("num_threads"),
            "library": os.path.basename(d.get("filepath", "")),
        }
        for d in threadpool_info()
    ]
    return {
        "libraries": libraries,
        "OPENBLAS_CORETYPE": os.environ.get("OPENBLAS_CORETYPE"),
        "OPENBLAS_L2_SIZE": os.environ.get("OPENBLAS_L2_SIZE"),
    }

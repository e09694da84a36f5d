"""What every part of ``handopt bench`` shares: best-of timing, peak memory, the machine's
description, and the command line of a part's own process."""
from __future__ import annotations

import argparse
import json
import math
import os
import platform
import resource
import sys
import time
from pathlib import Path
from typing import Callable, Mapping

import numpy as np
import torch

from handopt.lazy import lazy
from handopt.manifold.fastproject import kernel_name, native_kernel_available
from handopt.native.loader import cpu_flags

GPy = lazy("GPy")

SOFT_SIZES = (2000, 20000, 200000)        # the soft part's latent points, each size in its own process
MEMORY_SIZES = (1_000_000, 10_000_000)    # the memory part's samples (--quick: MEMORY_SIZES_QUICK)
MEMORY_SIZES_QUICK = (100_000, 1_000_000)

# instruction-set flags (/proc/cpuinfo names) that decide which projection kernel can run
ISA_FLAGS = frozenset({"sse4_2", "avx", "avx2", "fma", "avx512f", "avx512bw", "avx512vl", "avx512_bf16",
                       "amx_tile", "amx_bf16", "amx_int8", "asimd", "sve", "sve2"})


def rss_mib() -> float:
    """Peak resident memory of this process so far (``ru_maxrss``), MiB."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def best(fn, repeat: int = 3, min_time: float = 0.0, max_calls: int | None = None):
    """(best seconds, last result) over ``repeat`` calls (more while under ``min_time`` total, at most
    ``max_calls``, default 10 x ``repeat``)."""
    cap = 10 * repeat if max_calls is None else max(int(max_calls), repeat)
    fastest, out, total, n = math.inf, None, 0.0, 0
    while n < repeat or (total < min_time and n < cap):
        t = time.perf_counter()
        out = fn()
        dt = time.perf_counter() - t
        fastest, total, n = min(fastest, dt), total + dt, n + 1
    return fastest, out


def gpy_version() -> str | None:
    """GPy's version ("installed" when it names none), None when it cannot be imported."""
    try:
        return getattr(GPy, "__version__", "installed")
    except Exception:
        return None


def machine_info() -> dict:
    try:
        cpu = next(l.split(":", 1)[1].strip() for l in Path("/proc/cpuinfo").read_text().splitlines()
                   if l.startswith("model name"))
    except (OSError, StopIteration):
        cpu = platform.processor()
    gpy = gpy_version()
    a = torch.randn(1536, 1536)
    gflops = {}
    threads = torch.get_num_threads()
    for th in sorted({1, threads}):
        torch.set_num_threads(th)
        a @ a
        t, _ = best(lambda: a @ a, 3)
        gflops[str(th)] = 2 * 1536 ** 3 / t / 1e9
    torch.set_num_threads(threads)
    return {"cores": os.cpu_count(), "torch_threads": torch.get_num_threads(), "cpu": cpu,
            "sgemm_gflops_by_threads": gflops,
            "python": platform.python_version(), "torch": torch.__version__, "numpy": np.__version__,
            "gpy": gpy, "native_kernel": native_kernel_available(), "projection_kernel": kernel_name(),
            "isa": sorted(cpu_flags() & ISA_FLAGS),
            "kernel_env": {k: os.environ[k]
                           for k in ("HANDOPT_KERNEL", "HANDOPT_AMX", "HANDOPT_AVX512", "HANDOPT_NATIVE")
                           if k in os.environ},
            "omp_wait_policy": os.environ.get("OMP_WAIT_POLICY"), "platform": platform.platform()}


def part_main(module: str, parts: Mapping[str, Callable[[str | None, bool], dict]], argv=None) -> int:
    """The command line of a part's process, ``python -m handopt.reports.bench.MODULE PART [ARG]
    [--quick]``: runs ``parts[PART](ARG, quick)`` with ``HANDOPT_BENCH_THREADS`` torch threads (default:
    every core) and prints its result as one JSON line (what :func:`handopt.reports.bench.run_part`
    reads)."""
    p = argparse.ArgumentParser(prog=f"python -m handopt.reports.bench.{module}")
    p.add_argument("name", choices=list(parts))
    p.add_argument("hand", nargs="?")
    p.add_argument("--quick", action="store_true")
    a = p.parse_args(sys.argv[1:] if argv is None else argv)
    torch.set_num_threads(int(os.environ.get("HANDOPT_BENCH_THREADS", os.cpu_count() or 1)))
    print(json.dumps(parts[a.name](a.hand, a.quick), default=float))
    return 0

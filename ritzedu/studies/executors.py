"""Running a study's samples: serially, on a process pool, or on any ``concurrent.futures.Executor``
(a Dask cluster through ``client.get_executor()``).

Samples go out in batches (one task per batch, so the per-task overhead - pickling
the job, a scheduler round trip - is paid once per batch, not per sample). The
job carries numbers and arrays only (the nominal results an analysis needs); each
sample's system is assembled where it runs. A sample that raises records
its error; a KeyboardInterrupt stops the study and keeps the rows finished so far.
"""

from __future__ import annotations

import os
import time

import numpy as np

__all__ = ["Job", "run_batch", "run", "default_executor", "make_executor", "check_sendable", "POOL_THRESHOLD",
           "WORKER_BYTES"]

#: studies with at least this many samples run on a local process pool by default
POOL_THRESHOLD = 400
#: memory of one worker process, bytes: an interpreter with numpy and scipy and one assembled
#: system (issue 22 saw 24 workers hold 2.3 GB, about 96 MB each)
WORKER_BYTES = 100 * 2 ** 20

class Job:
    """Everything a worker needs: the nominal rotor, how to assemble it, the paths, the analysis."""

    def __init__(self, rotor, basis, terms, rotation_basis, rotation_terms, paths, analysis):
        self.rotor = rotor
        self.assembly = (basis, terms, rotation_basis, rotation_terms)
        self.paths = list(paths)
        self.analysis = analysis

    def system_at(self, values):
        """The assembled system of the nominal rotor with the paths set to ``values``."""
        from ..model.edit import with_parameters

        return self.build(with_parameters(self.rotor, dict(zip(self.paths, (float(v) for v in values)))))

    def build(self, rotor):
        from ..assembly import assemble

        basis, terms, rotation_basis, rotation_terms = self.assembly
        return assemble(rotor, basis, terms, rotation_basis=rotation_basis, rotation_terms=rotation_terms)


def evaluate(job, index, values):
    """``(index, scalars, curves, error)`` for one sample; never raises (but KeyboardInterrupt)."""
    try:
        scalars, curves = job.analysis(job.system_at(values), np.asarray(values, dtype=float), job.system_at)
        return index, scalars, curves, None
    except Exception as exc:  # a failing sample records its error and never stops the study
        return index, {}, {}, f"{type(exc).__name__}: {exc}"


def run_batch(job, batch):
    """Evaluate a batch ``[(index, values), ...]``: a list of :func:`evaluate` results."""
    return [evaluate(job, index, values) for index, values in batch]


def _workers(executor):
    for name in ("_max_workers",):
        value = getattr(executor, name, None)
        if isinstance(value, int) and value > 0:
            return value
    client = getattr(executor, "_client", None)
    if client is not None:
        try:
            return max(1, sum(w.get("nthreads", 1) for w in client.scheduler_info()["workers"].values()))
        except Exception:  # an unreachable scheduler: let the submission report it
            return 2
    return 2


def default_executor(samples, workers=None):
    """``None`` (serial) below :data:`POOL_THRESHOLD` samples or on one core, else a process pool
    (by default one worker per core, as many as the memory budget holds at :data:`WORKER_BYTES` each)."""
    from .._budget import check_memory, max_memory

    cores = os.cpu_count() or 1
    if workers is None and (samples < POOL_THRESHOLD or cores < 2):
        return None
    if workers is None:
        workers = max(1, min(cores, int(max_memory() // WORKER_BYTES)))
    check_memory(workers * WORKER_BYTES, f"executor = {workers}: a pool of {workers} worker processes",
                 "use fewer workers")
    from concurrent.futures import ProcessPoolExecutor

    return ProcessPoolExecutor(max_workers=workers)


def make_executor(executor, samples):
    """``(executor to use or None for serial, the pool to shut down afterwards or None)`` for the
    ``executor`` argument of :func:`ritzedu.study`; anything else is a StudyError naming it."""
    from .._validate import _show, whole
    from .sampling import StudyError

    if executor is None:
        pool = default_executor(samples)
        return pool, pool
    if isinstance(executor, str) and executor == "serial":
        return None, None
    if isinstance(executor, int) and not isinstance(executor, bool):
        pool = default_executor(samples, workers=whole("executor", executor, minimum=1, error=StudyError))
        return pool, pool
    if callable(getattr(executor, "submit", None)) and not isinstance(executor, (str, bytes, type)):
        return executor, None
    raise StudyError(f"executor = {_show(executor)}: expected None (automatic), 'serial', a number of worker "
                     "processes >= 1, or a concurrent.futures.Executor (e.g. a Dask client.get_executor())")


def _dumps_for(executor):
    """The serialiser ``executor`` sends work with: none for threads (nothing leaves the process),
    ``pickle`` for a process pool, cloudpickle (which also sends lambdas) for others such as Dask."""
    import pickle
    from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

    if isinstance(executor, ThreadPoolExecutor):
        return None
    if isinstance(executor, ProcessPoolExecutor):
        return pickle.dumps
    try:
        import cloudpickle
    except ImportError:
        return pickle.dumps
    return cloudpickle.dumps


def check_sendable(job, executor, automatic):
    """``executor``, or None (run serially) when the job cannot be sent to its workers.

    A process pool sends each batch to its workers by pickling the job; a job that cannot be
    pickled (a lambda or a function defined inside another as ``analysis``) makes the pool hang
    or raise a bare PicklingError part-way. So it is pickled once here, before any sample runs.
    If it fails: with the executor chosen automatically (``executor=None``) the study runs
    serially, with a :class:`~ritzedu.errors.RitzeduWarning` saying so; with an executor the
    caller asked for, a :class:`~ritzedu.studies.sampling.StudyError` naming ``analysis``.
    """
    if executor is None:
        return None
    dumps = _dumps_for(executor)
    if dumps is None:
        return executor
    try:
        dumps(job)
        return executor
    except Exception as exc:  # noqa: BLE001 - PicklingError, AttributeError, TypeError: all mean "cannot send"
        reason = f"{type(exc).__name__}: {' '.join(str(exc).split())}"
    try:
        dumps(job.analysis)
        culprit = "the study's rotor or analysis"
    except Exception:  # noqa: BLE001
        func = getattr(job.analysis, "func", job.analysis)
        culprit = f"analysis = {getattr(func, '__qualname__', None) or type(func).__name__}"
    if automatic:
        import warnings

        from ..errors import RitzeduWarning

        warnings.warn(f"{culprit} cannot be sent to worker processes ({reason}); running the samples serially "
                      "in this process. Define the function at module level (def f(system): ...) to use a "
                      "process pool, or pass executor='serial' to say so", RitzeduWarning, stacklevel=4)
        return None
    from .sampling import StudyError

    raise StudyError(f"{culprit} cannot be sent to the executor's worker processes ({reason}): define the "
                     "function at module level (def f(system): ..., not a lambda or a function inside "
                     "another), or pass executor='serial'")


def batches(samples, size):
    """``[[(index, values), ...], ...]`` of at most ``size`` samples each."""
    rows = list(enumerate(samples))
    return [rows[i:i + size] for i in range(0, len(rows), size)]


def run(job, samples, executor=None, batch_size=None, progress=None):
    """Evaluate every row of ``samples`` ``(N, P)``: ``(results sorted by index, interrupted, seconds)``.

    ``executor`` None runs serially (one sample per batch); otherwise batches of
    ``batch_size`` (default: about 8 batches per worker, at most 200 samples) are submitted.
    ``progress``: True, False or None (a tqdm.auto bar when the study runs longer than a second).
    """
    start = time.perf_counter()
    n = len(samples)
    if batch_size is None:
        batch_size = 1 if executor is None else max(1, min(200, -(-n // (8 * _workers(executor)))))
    work = batches(samples, int(batch_size))
    bar = _bar(n, progress)
    results, interrupted = [], False
    try:
        if executor is None:
            for batch in work:
                part = run_batch(job, batch)
                results += part
                bar.update(len(part))
        else:
            from concurrent.futures import as_completed

            try:
                futures = [executor.submit(run_batch, job, batch) for batch in work]
            except RuntimeError as exc:  # a pool that was shut down, a closed client
                from .sampling import StudyError

                raise StudyError(f"executor = {type(executor).__name__}: it takes no more work ({exc}); pass an "
                                 "executor that is running, or executor='serial'") from None
            try:
                for future in as_completed(futures):
                    part = future.result()
                    results += part
                    bar.update(len(part))
            except KeyboardInterrupt:
                for f in futures:
                    f.cancel()
                raise
    except KeyboardInterrupt:
        interrupted = True
    finally:
        bar.close()
    results.sort(key=lambda r: r[0])
    return results, interrupted, time.perf_counter() - start


class _NoBar:
    def update(self, k):
        pass

    def close(self):
        pass


def _in_kernel() -> bool:
    """True inside a running Jupyter kernel (IPython's shell has a kernel), not merely when
    ipykernel was imported (a test run imports it too)."""
    import sys

    ipython = sys.modules.get("IPython")
    try:
        shell = ipython.get_ipython() if ipython is not None else None
    except Exception:  # noqa: BLE001 - an IPython without get_ipython: no kernel
        shell = None
    return getattr(shell, "kernel", None) is not None


def _bar(total, progress):
    """A tqdm bar: with ``progress=True`` always; with None only where someone watches (a terminal's
    stderr, or a Jupyter kernel), never in front of a piped command's error line."""
    import sys

    if progress is False:
        return _NoBar()
    if progress is None and not _in_kernel():
        try:
            watched = sys.stderr is not None and sys.stderr.isatty()
        except (AttributeError, ValueError):
            watched = False
        if not watched:
            return _NoBar()
    from tqdm.auto import tqdm

    # delay: the bar appears only when the study runs longer than a second (unless progress=True)
    return tqdm(total=total, unit="sample", desc="study", delay=0.0 if progress else 1.0, leave=False)

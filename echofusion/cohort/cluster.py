"""The Dask client a cohort runs on: a ``LocalCluster`` sized to this machine, or an existing
scheduler (for example one that dask-jobqueue started on SLURM; docs/cohort.md).

Local sizing: one single-threaded worker process per task slot, ``workers`` = the given number,
else min(sequences, cores); each task may use ``cores // workers`` threads in torch, OpenVINO and
Open3D (set through ``OMP_NUM_THREADS``, ``MKL_NUM_THREADS``, ``OPENBLAS_NUM_THREADS`` in the
worker's environment and passed to the task), so that the workers together never ask for more
threads than there are cores.
"""

from __future__ import annotations

import contextlib
import dataclasses
import logging
import os

from echofusion.errors import InputError, MissingDependencyError

THREAD_VARIABLES = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS")


@dataclasses.dataclass(frozen=True)
class LocalPlan:
    """A local cluster: ``workers`` processes of one Dask thread, ``threads_per_task`` library
    threads for each task."""

    workers: int
    threads_per_task: int


def available_cores() -> int:
    """Cores this process may run on (its CPU affinity, as SLURM and containers restrict it)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def local_plan(tasks: int, workers: int | None = None, cores: int | None = None) -> LocalPlan:
    """The local cluster for ``tasks`` sequences (see the module docstring)."""
    cores = cores or available_cores()
    if workers is not None and workers < 1:
        raise InputError(f"--workers must be at least 1, got {workers}")
    n = workers if workers is not None else min(max(1, tasks), cores)
    return LocalPlan(workers=n, threads_per_task=max(1, cores // n))


def _distributed():
    try:
        import distributed
    except ImportError:
        raise MissingDependencyError("echofusion cohort needs Dask distributed: pip install 'echofusion[cluster]' "
                                     "(or pip install 'dask[distributed]')") from None
    return distributed


@contextlib.contextmanager
def open_client(scheduler: str | None = None, plan: LocalPlan | None = None):
    """A ``distributed.Client``: on ``scheduler`` (an address such as ``tcp://host:8786`` or a
    scheduler file ``*.json``) or on a new LocalCluster made from ``plan``; closed on exit."""
    distributed = _distributed()
    if scheduler:
        kwargs = {"scheduler_file": scheduler} if scheduler.endswith(".json") else {"address": scheduler}
        try:
            client = distributed.Client(timeout="30s", **kwargs)
        except (OSError, TimeoutError, ValueError) as exc:
            raise InputError(f"cannot reach the Dask scheduler {scheduler}: {exc}") from None
        with client:
            yield client
        return
    plan = plan or local_plan(1)
    env = {name: str(plan.threads_per_task) for name in THREAD_VARIABLES}
    with distributed.LocalCluster(n_workers=plan.workers, threads_per_worker=1, processes=True, env=env,
                                  dashboard_address=":0", silence_logs=logging.ERROR) as cluster, \
            distributed.Client(cluster) as client:
        yield client

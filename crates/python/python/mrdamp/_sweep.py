"""Sweeps: a grid of :func:`mrdamp.simulate` runs, in grid order, on any executor."""

from __future__ import annotations

import concurrent.futures
import itertools
from typing import Any, Iterable, Mapping

from ._mrdamp import simulate

#: The keyword names of :func:`mrdamp.simulate` a grid may vary (its settings; ``signals``
#: is always off in a sweep).
SIMULATE_SETTINGS = (
    "plant",
    "road",
    "suspension",
    "speed",
    "seed",
    "duration",
    "dt",
    "substeps",
    "base",
    "damper_params",
    "network",
    "vehicle_params",
    "controller_params",
    "smc_lambda",
    "smc_mu",
    "smc_phi",
    "smc_boundary",
    "smc_c_ref",
    "smc_k_ref",
    "smc_m0",
    "smc_m_ref",
    "scenario",
)


def _values(name: str, values: Any) -> list:
    if isinstance(values, (str, bytes)) or not isinstance(values, Iterable):
        return [values]
    values = list(values)
    if not values:
        raise ValueError(f"grid[{name!r}] = []: must hold at least one value")
    return values


def expand_grid(grid: Mapping[str, Any]) -> list[dict[str, Any]]:
    """The runs of ``grid``: every combination of its values, as keyword dicts of
    :func:`mrdamp.simulate`, in grid order (the product over the keys in the dict's order,
    the last key varying fastest). A value that is not a list is one value."""
    unknown = [k for k in grid if k not in SIMULATE_SETTINGS]
    if unknown:
        raise ValueError(
            f"grid keys {unknown}: must be keyword names of simulate ({', '.join(SIMULATE_SETTINGS)})"
        )
    for required in ("plant", "road", "suspension"):
        if required not in grid and "scenario" not in grid:
            raise ValueError(f"grid: has no {required!r} (simulate requires it without a scenario)")
    names = list(grid)
    columns = [_values(n, grid[n]) for n in names]
    return [dict(zip(names, combo)) for combo in itertools.product(*columns)]


def run_one(settings: Mapping[str, Any]) -> dict[str, Any]:
    """One run of a sweep: ``{"scenario", "metrics"}`` of :func:`mrdamp.simulate`. A
    module-level function, so that process pools and Dask workers can unpickle it."""
    result = simulate(**settings, signals=False)
    return {"scenario": result["scenario"], "metrics": result["metrics"]}


def run_chunk(chunk: list[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """Several runs of a sweep in one task (see :func:`run_one`)."""
    return [run_one(settings) for settings in chunk]


def sweep(grid: Mapping[str, Any], executor: Any = None, chunksize: int | None = None) -> list[dict[str, Any]]:
    """Runs every combination of ``grid`` (see :func:`expand_grid`) and returns one
    ``{"scenario", "metrics"}`` dict per run, in grid order, whatever order they finish in.

    ``grid`` maps :func:`mrdamp.simulate`'s keyword names to lists of values, e.g.
    ``{"plant": ["quarter-car"], "road": ["random"], "suspension": ["passive",
    "skyhook+cs"], "seed": [1, 2]}``.

    ``executor`` is ``None`` (run here, one after another), any
    ``concurrent.futures.Executor`` (a ``ThreadPoolExecutor`` runs in parallel, since each
    run releases the GIL; a ``ProcessPoolExecutor``), or a ``dask.distributed.Client``
    (``Client(LocalCluster(...))``, or ``Client("tcp://scheduler:8786")`` for a cluster whose
    workers have ``mrdamp`` installed), whose ``map``/``gather`` submit all tasks at once.
    ``chunksize`` runs go into one task (default 1 for an Executor; for a Dask client about
    8 tasks per worker, so that scheduling costs little per run). Each run is deterministic,
    so every executor and chunk size gives identical results.
    """
    runs = expand_grid(grid)
    if executor is None:
        return [run_one(r) for r in runs]
    if chunksize is not None and chunksize < 1:
        raise ValueError(f"chunksize = {chunksize}: must be >= 1")
    if not isinstance(executor, concurrent.futures.Executor) and hasattr(executor, "gather"):
        if chunksize is None:
            workers = max(1, len(executor.scheduler_info().get("workers", {})))
            chunksize = max(1, len(runs) // (8 * workers))
        chunks = [runs[i : i + chunksize] for i in range(0, len(runs), chunksize)]
        return [r for chunk in executor.gather(executor.map(run_chunk, chunks)) for r in chunk]
    if not isinstance(executor, concurrent.futures.Executor):
        raise TypeError(
            f"executor = {executor!r}: must be None, a concurrent.futures.Executor "
            "or a dask.distributed.Client"
        )
    return list(executor.map(run_one, runs, chunksize=chunksize or 1))

"""mrdamp.sweep: grid order, executors, and Dask's distributed scheduler."""

import concurrent.futures
import os

import pytest

import mrdamp

GRID = {
    "plant": ["quarter-car"],
    "road": ["random"],
    "suspension": ["passive", "skyhook+cs"],
    "seed": [1, 2],
    "duration": [0.5],
}


def test_the_grid_expands_in_order_last_key_fastest():
    runs = mrdamp.expand_grid(GRID)
    assert [(r["suspension"], r["seed"]) for r in runs] == [
        ("passive", 1), ("passive", 2), ("skyhook+cs", 1), ("skyhook+cs", 2),
    ]
    assert mrdamp.expand_grid({"plant": "seat", "road": "bump", "suspension": "passive"}) == [
        {"plant": "seat", "road": "bump", "suspension": "passive"}
    ]
    with pytest.raises(ValueError, match="keyword names"):
        mrdamp.expand_grid({**GRID, "sped": [1]})
    with pytest.raises(ValueError, match="suspension"):
        mrdamp.expand_grid({"plant": ["seat"], "road": ["bump"]})


def local():
    return mrdamp.sweep(GRID)


def test_each_run_is_the_simulation_of_its_settings():
    results = local()
    assert len(results) == 4
    for run, result in zip(mrdamp.expand_grid(GRID), results):
        assert set(result) == {"scenario", "metrics"}
        one = mrdamp.simulate(**run, signals=False)
        assert result == {"scenario": one["scenario"], "metrics": one["metrics"]}
        assert result["scenario"]["road"]["seed"] == run["seed"]
    # Different seeds, different roads, different metrics.
    assert results[0]["metrics"] != results[1]["metrics"]


def test_thread_and_process_pools_give_identical_results():
    expected = local()
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        assert mrdamp.sweep(GRID, executor=pool) == expected
    with concurrent.futures.ProcessPoolExecutor(max_workers=2) as pool:
        assert mrdamp.sweep(GRID, executor=pool) == expected
        assert mrdamp.sweep(GRID, executor=pool, chunksize=3) == expected
        with pytest.raises(ValueError, match="chunksize"):
            mrdamp.sweep(GRID, executor=pool, chunksize=0)
    with pytest.raises(TypeError, match="executor"):
        mrdamp.sweep(GRID, executor=object())


def test_dask_local_cluster_gives_identical_results():
    if os.environ.get("MRDAMP_REQUIRE_DASK"):
        import dask.distributed  # noqa: F401 (.ci/run installs it: fail, never skip)
    distributed = pytest.importorskip("dask.distributed")
    expected = local()
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            assert mrdamp.sweep(GRID, executor=client) == expected
            assert mrdamp.sweep(GRID, executor=client, chunksize=3) == expected
            assert mrdamp.sweep(GRID, executor=client.get_executor()) == expected

"""A study gives the same rows serially, on a local process pool and on a Dask LocalCluster.

The samples are drawn in the calling process and each sample's computation is the same code on
the same inputs wherever it runs, so the rows must be equal - bit for bit, not just close.
"""

import pandas.testing as pdt
import pytest

import ritzedu as rz

VARY = {"bearings[0].kyy": "normal(407.4, 20)", "disks[0].mass_ratio": "uniform(0.45, 0.50)"}
SAMPLES = 16


@pytest.fixture(scope="module")
def serial(lee_system):
    return rz.study(lee_system, VARY, samples=SAMPLES, seed=11, executor="serial", progress=False)


def test_process_pool_rows_equal_the_serial_rows(lee_system, serial):
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=2) as pool:
        result = rz.study(lee_system, VARY, samples=SAMPLES, seed=11, executor=pool, batch_size=3, progress=False)
    pdt.assert_frame_equal(result.frame, serial.frame, check_exact=True)


def test_a_worker_count_builds_and_closes_its_own_pool(lee_system, serial):
    result = rz.study(lee_system, VARY, samples=SAMPLES, seed=11, executor=2, progress=False)
    pdt.assert_frame_equal(result.frame, serial.frame, check_exact=True)


@pytest.mark.parametrize("processes", [False, True])
def test_dask_local_cluster_rows_equal_the_serial_rows(lee_system, serial, processes):
    distributed = pytest.importorskip("distributed")
    # loopback only: in-process transport, or two small worker processes on 127.0.0.1
    options = dict(n_workers=1, threads_per_worker=2) if not processes else \
        dict(n_workers=2, threads_per_worker=1, host="127.0.0.1", memory_limit="400MB")
    with distributed.LocalCluster(processes=processes, dashboard_address=None, **options) as cluster, \
            distributed.Client(cluster, timeout=60) as client:
        result = rz.study(lee_system, VARY, samples=SAMPLES, seed=11, executor=client.get_executor(), batch_size=4,
                          progress=False)
    pdt.assert_frame_equal(result.frame, serial.frame, check_exact=True)


def test_samples_go_out_in_batches():
    from ritzedu.studies.executors import batches

    out = batches([[1.0], [2.0], [3.0], [4.0], [5.0]], 2)
    assert [[i for i, _ in b] for b in out] == [[0, 1], [2, 3], [4]]

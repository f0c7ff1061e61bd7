"""Shared test fixtures."""

import pytest


@pytest.fixture(scope="module")
def single_blas_thread():
    """Many small dense eigenproblems: BLAS threads only fight each other on a shared machine."""
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:
        yield
        return
    with threadpool_limits(1):
        yield

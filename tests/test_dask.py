"""Sweeps on a ``dask.distributed`` cluster give exactly the serial results.

A kp-ki stability map (Theorem 1) and an Omega0 sweep of simulations run on a
``LocalCluster`` of two worker processes through ``client.get_executor()``, the executor
every sweep of the package accepts.
"""

from __future__ import annotations

import numpy as np
import pytest

distributed = pytest.importorskip("distributed")

from drilltutor import experiments as X  # noqa: E402
from drilltutor.models import Filippov, SweepOptions, sweep_omega0  # noqa: E402
from drilltutor.parallel import map_jobs  # noqa: E402
from drilltutor.theorem1 import stability_map  # noqa: E402

KPS = (0.0, 1e-3, 0.03)
KIS = (1.0, 10.0, 300.0)
OMEGA0 = (2.0, 5.0, 12.0)
SWEEP = SweepOptions(scheme=Filippov(20), t_end=20.0, batch_size=1)


@pytest.fixture(scope="module")
def executor():
    import logging

    logging.getLogger("distributed").setLevel(logging.WARNING)
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        yield client.get_executor()


def test_kpki_map_on_dask_equals_serial(executor):
    kw = dict(mu="mu_max", mu_fraction=0.99, progress=False)  # the paper's Fig. 6 criterion
    serial = stability_map(2, KPS, KIS, **kw)
    remote = stability_map(2, KPS, KIS, executor=executor, **kw)
    assert serial.verdicts.shape == (len(KPS), len(KIS))
    assert np.array_equal(serial.verdicts, remote.verdicts)
    assert np.array_equal(serial.t, remote.t, equal_nan=True)
    # not a trivial map: both verdicts occur
    assert {"feasible", "infeasible"} <= set(serial.verdicts.ravel().tolist())


def test_omega0_sweep_on_dask_equals_serial(executor):
    serial = sweep_omega0(OMEGA0, options=SWEEP, progress=False)
    remote = sweep_omega0(OMEGA0, options=SWEEP, executor=executor, progress=False)
    assert np.array_equal(serial.omega0, remote.omega0)
    assert len(remote.stats) == len(OMEGA0)
    for a, b in zip(serial.stats, remote.stats, strict=True):
        assert a == b
    for a, b in zip(serial.peaks + serial.troughs, remote.peaks + remote.troughs, strict=True):
        assert np.array_equal(a, b)


def test_map_jobs_and_an_experiment_on_dask(executor):
    assert map_jobs(abs, [-3, 2, -1], executor=executor, progress=False) == [3, 2, 1]
    res = X.Resolution(**{**X.QUICK.__dict__, "alpha_orders": (0, 1)})
    assert X.decay_table(res, executor=executor) == X.decay_table(res)

"""``analyze`` on a ``dask.distributed`` cluster (and ``--scheduler``) equals a serial run.

A ``LocalCluster`` of two worker processes runs the analysis through
``client.get_executor()``, and the command line reaches the same cluster by its address.
"""

from __future__ import annotations

import contextlib
import io
import json

import pytest

distributed = pytest.importorskip("distributed")

from drilltutor.analyze import AnalyzeOptions, analyze  # noqa: E402
from drilltutor.cli import main  # noqa: E402

OPTS = AnalyzeOptions(N=0, bound="stick", t_end=80.0, cells=20)
SPEEDS = (3.0, 8.0)


@pytest.fixture(scope="module")
def cluster():
    import logging

    logging.getLogger("distributed").setLevel(logging.WARNING)
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1,
                                  dashboard_address=None) as c, distributed.Client(c) as client:
        yield c, client


def _no_time(d: dict) -> dict:
    return {k: v for k, v in d.items() if k != "seconds"}


def test_analyze_on_dask_equals_serial(cluster):
    _, client = cluster
    serial = analyze("paper", SPEEDS, options=OPTS)
    remote = analyze("paper", SPEEDS, options=OPTS, executor=client.get_executor())
    assert remote == serial  # every field, traces included (seconds excluded by design)
    assert _no_time(remote.as_json()) == _no_time(serial.as_json())
    # not trivial: stick-slip at 3 rad/s, none at 8 rad/s from rest on the paper's string
    assert [p.linearised["stable"] for p in serial.set_points] == [False, True]


def test_cli_scheduler_flag_equals_serial(cluster):
    c, _ = cluster
    argv = ["analyze", "shallow", "--omega0", "3,8", "--N", "0", "--bound", "stick",
            "--t-end", "80", "--cells", "20", "--json", "--no-progress"]
    outs = []
    for extra in ([], ["--scheduler", c.scheduler_address]):
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            assert main(argv + extra) == 0
        outs.append([_no_time(a) for a in json.loads(buf.getvalue())["analyses"]])
    assert outs[0] == outs[1]


def test_stability_map_scheduler_flag_equals_serial(cluster):
    c, _ = cluster
    argv = ["stability-map", "--N", "0", "--grid", "3", "--json"]
    outs = []
    for extra in ([], ["--scheduler", c.scheduler_address]):
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            assert main(argv + extra) == 0
        outs.append(json.loads(buf.getvalue()))
    assert outs[0] == outs[1]


def _json_of(argv: list[str]) -> dict:
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        assert main(argv) == 0
    return json.loads(buf.getvalue())


def test_reproduce_scheduler_equals_serial(cluster, tmp_path):
    c, _ = cluster
    outs = []
    for name, extra in (("serial", []), ("dask", ["--scheduler", c.scheduler_address])):
        _json_of(["reproduce", str(tmp_path / name), "--quick", "--no-progress", "--only",
                  "tab:alpha,tab:normParameters", "--json", *extra])
        numbers = json.loads((tmp_path / name / "numbers.json").read_text())
        numbers.pop("timings_s")
        outs.append(numbers)
    assert outs[0] == outs[1] and outs[0]["comparisons"]

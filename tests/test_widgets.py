"""The kernel-free figure behind every explorer's static rendering; the face module."""

import json
import re

import numpy as np
import pytest

from drilltutor import widgets
from drilltutor.plots.kernelfree import Control, build, compact


def _spec(kf):
    """The page's JSON with shared arrays resolved (as the page script does)."""
    html = kf._repr_html_()
    m = re.search(r'<script type="application/json" class="dt-kf-data">(.*?)</script>', html,
                  re.S)
    spec = json.loads(m.group(1).replace("<\\/", "</"))

    def res(d):
        if d is None:
            return None
        return {k: spec["arrays"][v] if k in ("x", "y") and isinstance(v, int) else v
                for k, v in d.items()}

    spec["traces"] = [res(t) for t in spec["traces"]]
    for f in spec["frames"].values():
        f["data"] = [res(d) for d in f["data"]]
    return html, spec


def test_compact_keeps_gaps_and_four_digits():
    assert compact([1.23456, np.inf, np.nan, -2]) == [1.235, None, None, -2.0]


def test_build_precomputes_every_state_and_bounds_the_grid():
    c = [Control("a", "a", (1.0, 2.0), 1), Control("b", "b", ("x", "y", "z"), kind="select")]
    kf = build(c, lambda a, b: {"data": [{"y": [a, len(b)]}], "title": f"{a}{b}"},
               [{"type": "scatter"}], {})
    html, spec = _spec(kf)
    assert set(spec["frames"]) == {f"{i},{j}" for i in range(2) for j in range(3)}
    assert spec["frames"]["1,2"]["data"][0]["y"] == [2.0, 1.0]
    assert kf.default_key() == "1,0"
    assert html.count('type="range"') == 1 and html.count("<select") == 1
    with pytest.raises(ValueError, match="max_frames"):
        build(c, lambda a, b: {}, [], {}, max_frames=5)
    with pytest.raises(ValueError):
        Control("a", "a", ())


def test_widgets_is_the_explorer_face():
    from drilltutor import explorer
    from drilltutor.plots.kernelfree import KernelFreeFigure

    assert widgets.Explorer is explorer.Explorer and widgets.Slider is explorer.Slider
    assert widgets.KernelFreeFigure is KernelFreeFigure
    assert not [n for n in dir(widgets) if n.startswith(("explore_", "interactive"))]


def test_a_single_value_control_is_shown_fixed_not_as_an_inert_control():
    c = [Control("N", "N", (5,), fmt="{:d}"), Control("a", "a", (1.0, 2.0)),
         Control("m", "method", ("stick",), kind="select")]
    kf = build(c, lambda N, a, m: {"data": [{"y": [a]}], "title": f"{N}{a}{m}"},
               [{"type": "scatter"}], {})
    html, spec = _spec(kf)
    assert html.count('type="range"') == 1 and "<select" not in html
    # the page script still builds its frame key from every control, the fixed ones included
    assert html.count('type="hidden"') == 2 and set(spec["frames"]) == {"0,0,0", "0,1,0"}
    assert "dt-kf-fixed" in html and ">5</output>" in html and ">stick</output>" in html

"""Parameter tables rendered from the library, as real (escaped) tables."""

import math

import pytest

from drilltutor import tables
from drilltutor.paper import PRINTED
from drilltutor.parameters import PhysicalParameters


def test_normalized_table_values_come_from_normalize_and_printed_from_paper():
    rows = tables.normalized_table()
    assert rows[0] == ["parameter", "expression", "printed", "paper", "consistent"]
    by_name = {r[0]: r for r in rows[1:]}
    assert set(by_name) == set(tables.PRINTED_NORMALIZED)
    for key, row in by_name.items():
        assert row[2] == PRINTED[f"tab:normParameters/{key}"]
    assert round(by_name["alpha1"][3], 1) == 5.3
    L = PhysicalParameters().L
    assert abs(by_name["g"][4] - L * by_name["g"][3]) < 1e-12


def test_tables_follow_dataclasses():
    t = tables.physical_table(PhysicalParameters(L=1000.0))
    assert ["L", "Pipe length", 1000.0, "m"] in t
    assert len(tables.lumped_table()) == 8
    notation = tables.notation_rows()
    assert notation[0][0] == "symbol" and all(len(r) == 5 for r in notation)
    assert any(r[0] == r"$T_{sb}$" and r[3] == 15145.0 for r in notation)


def test_html_table_escapes_pipes_and_markup_and_typesets_math():
    t = tables.table([["quantity", "value"], ["||X~||_H", 1.5], ["$|\\tilde z_1|$", "<b>"],
                      ["missing", math.inf]])
    h = t._repr_html_()
    assert h.count("<tr>") == 4 and h.count("<td") == 6
    assert "<td class=\"dt-text\">||X~||_H</td>" in h  # a pipe is just a character in HTML
    assert "\\(|\\tilde z_1|\\)" in h and "$" not in h
    assert "&lt;b&gt;" in h and "<b>" not in h
    assert ">inf<" in h
    text = str(t)
    assert text.splitlines()[0].split() == ["quantity", "value"]


def test_table_from_columns_and_bad_rows():
    t = tables.table({"N": [1, 2], "mu": [0.1, 0.25]}, caption="decay")
    assert t.rows[0] == ("N", "mu") and t.rows[2] == (2, 0.25)
    assert "<caption>decay</caption>" in t._repr_html_()
    with pytest.raises(ValueError, match="row 1"):
        tables.table([["a", "b"], [1]])
    with pytest.raises(ValueError):
        tables.table([])


def test_no_markdown_table_builder_left():
    assert not hasattr(tables, "markdown")  # tables are HTML, never Markdown by concatenation


def test_typeset_turns_the_library_plain_names_into_math_and_leaves_math_alone():
    from drilltutor.tables import typeset

    assert typeset("max |z1 - Omega0| = 15.7; eps_P bounds |z1~| only") == (
        r"$\max|z_1 - \Omega_0|$ = 15.7; $\varepsilon_P$ bounds $|\tilde z_1|$ only")
    assert typeset("2 mu_max at kp = 1e-3, bounds ||X~||_H") == (
        r"$2\mu_{max}$ at $k_p$ = 1e-3, bounds $\|\tilde X\|_{\mathcal H}$")
    assert typeset(r"$\Omega_0$ stays; the skill, kind and nuance stay") == (
        r"$\Omega_0$ stays; the skill, kind and nuance stay")

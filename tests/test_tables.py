"""Parameter tables rendered from the library."""

from drilltutor import tables
from drilltutor.parameters import PhysicalParameters


def test_normalized_table_values_come_from_normalize():
    rows = tables.normalized_table()
    assert rows[0] == ["parameter", "expression", "printed", "paper", "consistent"]
    by_name = {r[0]: r for r in rows[1:]}
    assert set(by_name) == set(tables.PRINTED_NORMALIZED)
    assert round(by_name["alpha1"][3], 1) == 5.3
    L = PhysicalParameters().L
    assert abs(by_name["g"][4] - L * by_name["g"][3]) < 1e-12


def test_tables_follow_dataclasses_and_render_markdown():
    t = tables.physical_table(PhysicalParameters(L=1000.0))
    assert ["L", "Pipe length", 1000.0, "m"] in t
    md = tables.markdown(tables.friction_table())
    assert md.splitlines()[0] == "| symbol | meaning | value | unit |"
    assert "| T_sb | Static / friction torque | 1.514e+04 | N m |" in md
    assert len(tables.lumped_table()) == 8

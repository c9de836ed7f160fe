"""The curated public API of ``drilltutor``."""

import inspect

import pytest

import drilltutor


@pytest.mark.parametrize("name", drilltutor.__all__)
def test_public_names_resolve_to_objects(name):
    obj = getattr(drilltutor, name)
    assert not inspect.ismodule(obj), name


def test_unknown_attribute():
    with pytest.raises(AttributeError, match="no attribute"):
        drilltutor.not_a_thing  # noqa: B018

"""The explicit public API of ``drilltutor`` (``from ._x import name as name``, ``__all__``)."""

from __future__ import annotations

import ast
import inspect
import json
import subprocess
import sys
from pathlib import Path

import pytest

import drilltutor
from drilltutor import experiments

ROOT = Path(__file__).resolve().parents[1]
INIT = Path(drilltutor.__file__)
HEAVY = ("cvxpy", "sympy", "matplotlib")


def _imported_modules(code: str) -> set[str]:
    """Modules in ``sys.modules`` after running ``code`` in a fresh interpreter."""
    out = subprocess.run(
        [sys.executable, "-c", f"{code}\nimport json, sys\nprint(json.dumps(sorted(sys.modules)))"],
        capture_output=True, text=True, check=True,
        env={"PYTHONPATH": str(INIT.parents[1]), "PATH": "/usr/bin:/bin"})
    return set(json.loads(out.stdout.splitlines()[-1]))


@pytest.mark.parametrize("name", drilltutor.__all__)
def test_public_names_resolve_to_objects(name):
    obj = getattr(drilltutor, name)
    assert not inspect.ismodule(obj), name
    assert name in dir(drilltutor)


def test_all_has_no_duplicates():
    assert len(drilltutor.__all__) == len(set(drilltutor.__all__))
    assert len(experiments.__all__) == len(set(experiments.__all__))


def test_unknown_attribute():
    with pytest.raises(AttributeError, match="no attribute"):
        drilltutor.not_a_thing  # noqa: B018


def test_foundation_names_are_the_foundation_objects():
    from drilltutor import errors, limits, operating, parallel

    assert drilltutor.OperatingPoint is operating.OperatingPoint
    assert drilltutor.PAPER_POINT is operating.PAPER_POINT
    assert drilltutor.Limits is limits.Limits
    assert drilltutor.map_jobs is parallel.map_jobs
    assert drilltutor.ParameterError is errors.ParameterError


def test_import_drilltutor_defers_the_heavy_libraries():
    loaded = _imported_modules("import drilltutor")
    assert not {m.split(".")[0] for m in loaded} & set(HEAVY), sorted(
        m for m in loaded if m.split(".")[0] in HEAVY)
    loaded = _imported_modules("import drilltutor.experiments")
    assert not {m.split(".")[0] for m in loaded} & set(HEAVY)


def _init_tree() -> ast.Module:
    return ast.parse(INIT.read_text())


def test_reexports_are_explicit():
    """Every public name is a ``from .x import name as name`` of the stub ``__init__.pyi``."""
    stub = ast.parse((INIT.parent / "__init__.pyi").read_text(encoding="utf-8"))
    for node in stub.body:
        if isinstance(node, ast.ImportFrom):
            assert node.level == 1
            for a in node.names:
                assert a.asname == a.name, f"use 'from .{node.module} import {a.name} as {a.name}'"


FOUNDATION = {"_startup", "errors", "limits", "operating", "paper", "parallel", "parameters",
              "validate"}


def test_import_drilltutor_loads_only_the_foundation():
    """The command line imports the package first: beyond the foundation nothing loads until
    a name is used, so `drilltutor --help` stays fast (benchmarks/bench_cli.py)."""
    loaded = {m.split(".")[1] for m in _imported_modules("import drilltutor")
              if m.startswith("drilltutor.")}
    assert loaded <= FOUNDATION, sorted(loaded - FOUNDATION)
    assert set(drilltutor._EAGER) <= FOUNDATION


@pytest.mark.parametrize("name", sorted(drilltutor._NAMES))
def test_public_names_are_the_modules_objects(name):
    import importlib

    module = importlib.import_module(f"drilltutor.{drilltutor._NAMES[name]}")
    assert getattr(drilltutor, name) is getattr(module, name)


def test_package_is_typed():
    assert (INIT.parent / "py.typed").is_file()
    text = (ROOT / "pyproject.toml").read_text()
    assert "py.typed" in text


def _notebook_imports() -> list[tuple[str, str, str]]:
    rows = []
    for nb in sorted((ROOT / "book").glob("*.ipynb")):
        cells = json.loads(nb.read_text())["cells"]
        src = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
        src = "\n".join(ln for ln in src.splitlines() if not ln.lstrip().startswith(("%", "!")))
        try:
            tree = ast.parse(src)
        except SyntaxError:
            continue
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("drilltutor"):
                rows += [(nb.name, node.module, a.name) for a in node.names]
    return rows


@pytest.mark.parametrize("notebook, module, name", _notebook_imports())
def test_every_name_a_notebook_imports_exists(notebook, module, name):
    import importlib

    mod = importlib.import_module(module)
    assert hasattr(mod, name) or importlib.util.find_spec(f"{module}.{name}"), (
        f"{notebook}: from {module} import {name}")


@pytest.mark.parametrize("name", experiments.__all__)
def test_experiments_api_resolves(name):
    assert getattr(experiments, name) is not None


def test_the_stub_is_the_one_list_of_public_names():
    stub = ast.parse((INIT.parent / "__init__.pyi").read_text(encoding="utf-8"))
    listed = [a.asname or a.name for node in stub.body if isinstance(node, ast.ImportFrom)
              for a in node.names]
    assert listed == drilltutor.__all__
    # __init__.py itself names no public object: one list, not two kept in step by hand
    source = INIT.read_text(encoding="utf-8")
    for name in listed:
        assert f'"{name}"' not in source and f" {name} as " not in source, name
    for name in listed:  # each is documented where it is defined
        obj = getattr(drilltutor, name)
        if callable(obj):
            assert (obj.__doc__ or "").strip(), name


#: where the chapters import from: the package and a few public sub-packages (issue 19)
NOTEBOOK_PATHS = {"drilltutor", "drilltutor.plots", "drilltutor.exercises", "drilltutor.legendre",
                  "drilltutor.experiments", "drilltutor.explorers", "drilltutor.widgets",
                  "drilltutor.sharp"}


def test_notebooks_import_from_a_few_public_places():
    used = {(nb, module) for nb, module, _ in _notebook_imports()}
    outside = sorted(f"{nb}: {module}" for nb, module in used if module not in NOTEBOOK_PATHS)
    assert not outside, outside
    assert len(NOTEBOOK_PATHS) <= 8

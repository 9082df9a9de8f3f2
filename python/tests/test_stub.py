"""The type stub _puma560.pyi names what the extension has: every public function, class,
method and property, no more and no less (so that editors complete what exists)."""

import ast
import pathlib

import puma560
from puma560 import _puma560

STUB = pathlib.Path(puma560.__file__).with_name("_puma560.pyi")


def public(names):
    return {n for n in names if not n.startswith("__")}


def test_the_stub_lists_every_module_member():
    tree = ast.parse(STUB.read_text())
    stub = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    stub |= {t.target.id for t in tree.body if isinstance(t, ast.AnnAssign)}
    stub |= {t.targets[0].id for t in tree.body if isinstance(t, ast.Assign)}  # type aliases
    assert public(stub) - {"ArrayLike", "FloatArray"} == public(dir(_puma560))


def test_the_stub_lists_every_class_member():
    tree = ast.parse(STUB.read_text())
    for cls in (n for n in tree.body if isinstance(n, ast.ClassDef)):
        if cls.name in ("ModelError", "ScenarioError"):
            continue
        stub = {f.name for f in cls.body if isinstance(f, ast.FunctionDef)}
        stub |= {a.target.id for a in cls.body if isinstance(a, ast.AnnAssign)}
        assert public(stub) == {n for n in dir(getattr(_puma560, cls.name)) if not n.startswith("_")} | (
            public(stub) & {"__len__"}
        ), cls.name

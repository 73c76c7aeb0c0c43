"""The type stubs (foid/__init__.pyi) name what the package holds, with the parameters the
functions take; help() says what a spec holds."""

import ast
import inspect
import os
import re
import subprocess
import sys

import foid

STUB = os.path.join(os.path.dirname(foid.__file__), "__init__.pyi")
with open(STUB) as stub_file:
    TREE = ast.parse(stub_file.read())


def stub_names():
    names = set()
    for node in TREE.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.ImportFrom):
            names.update(alias.asname or alias.name for alias in node.names if alias.asname)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
    return names


def stub_parameters(function):
    arguments = function.args
    return ([a.arg for a in arguments.args if a.arg != "self"], [a.arg for a in arguments.kwonlyargs])


def runtime_parameters(function):
    """The parameters pybind11 writes into the first line of a function's docstring:
    name(a: T, b: T = d, *, c: T = d) -> R."""
    line = function.__doc__.splitlines()[0]
    inside = line[line.index("(") + 1:line.rindex(")")]
    positional, keyword, seen_star = [], [], False
    for parameter in re.split(r",\s*(?![^\[]*\])", inside):
        name = parameter.split(":")[0].strip()
        if name == "*":
            seen_star = True
        elif name and name != "self":
            (keyword if seen_star else positional).append(name)
    return positional, keyword


def test_the_stub_names_what_the_package_exports():
    exported = set(foid.__all__)
    assert stub_names() - {"_Spec", "_ArrayLike"} == exported
    assert all(hasattr(foid, name) for name in exported)


def test_functions_and_methods_take_the_stubs_parameters():
    stubbed = {node.name: node for node in TREE.body if isinstance(node, (ast.FunctionDef, ast.ClassDef))}
    for name in ("run", "model"):
        assert runtime_parameters(getattr(foid, name)) == stub_parameters(stubbed[name]), name
    methods = {node.name: node for node in stubbed["Client"].body if isinstance(node, ast.FunctionDef)}
    public = {name for name, _ in inspect.getmembers(foid.Client) if not name.startswith("_")}
    assert public == {name for name in methods if not name.startswith("_")}
    for name in public | {"__init__"}:
        assert runtime_parameters(getattr(foid.Client, name)) == stub_parameters(methods[name]), name


def test_help_says_what_a_spec_holds():
    for field in ("kind", "plant", "model_ora", "design", "experiment", "data", "SpecError", "JobFailed"):
        assert field in foid.run.__doc__
    assert "KeyboardInterrupt" in foid.run.__doc__


def test_mypy_stubtest_finds_the_stub_true_to_the_package(tmp_path):
    """mypy's stubtest (Debian mypy) imports the package and checks every name and type the
    stub declares; pybind11's metaclass is the one difference allowed (python/stubtest_allowlist.txt)."""
    allowlist = os.path.join(os.environ["FOID_SOURCE_DIR"], "python", "stubtest_allowlist.txt")
    run = subprocess.run([sys.executable, "-m", "mypy.stubtest", "foid", "--allowlist", allowlist],
                         capture_output=True, text=True, cwd=tmp_path)  # its cache in tmp_path
    assert run.returncode == 0, run.stdout + run.stderr

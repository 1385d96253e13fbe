"""The package's surface: __version__, a docstring on every public name, no name that is
both a function and an attribute, help() naming methods as they are called, and the
hand-written stubs (heavesim/_heavesim.pyi, _render.pyi) holding every public name."""

import ast
import importlib
import inspect
import pathlib
import pydoc
import re
import types

import pytest

import heavesim
from conftest import ROOT

PACKAGE = pathlib.Path(heavesim.__file__).parent
MODULES = ["heavesim", "heavesim._heavesim", "heavesim._render", "heavesim.controllers", "heavesim.envs",
           "heavesim.envs.core", "heavesim.envs.heave_env", "heavesim.envs.spaces", "heavesim.envs.vector"]


def public(obj):
    names = getattr(obj, "__all__", None)
    if names is None:
        names = [n for n in vars(obj) if not n.startswith("_")]
    return names


def own_doc(obj):
    """The docstring without pybind11's signature line (which it writes even with no docstring)."""
    doc = inspect.getdoc(obj) or ""
    name = getattr(obj, "__name__", "")
    lines = [ln for ln in doc.splitlines() if ln.strip()]
    if lines and name and re.match(rf"^(\d+\. )?{re.escape(name)}\(.*\)( -> .*)?$", lines[0]):
        lines = lines[1:]
    return "\n".join(lines).strip()


def members(cls):
    return {n: v for n, v in vars(cls).items() if not n.startswith("_")}


def test_version_is_the_projects():
    cmake = (ROOT / "CMakeLists.txt").read_text()
    version = re.search(r"project\(HeaveSim VERSION ([0-9.]+)", cmake).group(1)
    assert heavesim.__version__ == version
    assert heavesim._heavesim.__version__ == version


def test_every_public_name_has_a_docstring():
    missing = []
    for module_name in MODULES:
        module = importlib.import_module(module_name)
        if not own_doc(module):
            missing.append(module_name)
        for name in public(module):
            obj = getattr(module, name)
            if isinstance(obj, (str, int, float, tuple, dict, list)):
                continue  # data: documented where it is defined (a comment, the module's docstring)
            if isinstance(obj, types.ModuleType):
                continue
            if not own_doc(obj):
                missing.append(f"{module_name}.{name}")
            if inspect.isclass(obj):
                for member, value in members(obj).items():
                    if isinstance(value, (str, int, float, tuple, dict, list, type(None))):
                        continue  # class data (metadata, render_mode, spec)
                    target = value.__func__ if isinstance(value, (classmethod, staticmethod)) else value
                    if not own_doc(target):
                        missing.append(f"{module_name}.{name}.{member}")
    assert not missing, f"{len(missing)} public names without a docstring: {sorted(set(missing))}"


def test_no_name_is_both_a_function_and_an_attribute():
    functions = {n for n in public(heavesim) if callable(getattr(heavesim, n)) and not inspect.isclass(getattr(heavesim, n))}
    assert {"step", "reset", "run", "step_many"} <= functions
    clashes = []
    for name in public(heavesim):
        cls = getattr(heavesim, name)
        if not inspect.isclass(cls):
            continue
        for member, value in members(cls).items():
            if isinstance(value, property) or type(value).__name__ == "property":
                if member in functions:
                    clashes.append(f"{name}.{member}")
    assert not clashes, clashes
    assert not hasattr(heavesim.Data, "step")
    assert isinstance(vars(heavesim.Data)["step_count"], property)


def test_help_names_the_methods_as_called():
    for method in ("from_yaml", "from_dict"):
        text = pydoc.render_doc(getattr(heavesim.Model, method), renderer=pydoc.plaintext)
        assert f"{method}(" in text and f"_{method}" not in text, text
        assert getattr(heavesim.Model, method).__qualname__ == f"Model.{method}"


def stub_names(path):
    """{top-level name: set of member names (for classes) or None}."""
    tree = ast.parse(path.read_text())
    out = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            names = set()
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    names.add(item.name)
                elif isinstance(item, ast.AnnAssign):
                    names.add(item.target.id)
            out[node.name] = {n for n in names if not n.startswith("_")}
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            out[node.name] = None
        elif isinstance(node, ast.AnnAssign):
            out[node.target.id] = None
    return {n: v for n, v in out.items() if not n.startswith("_") or n == "__version__"}


@pytest.mark.parametrize("module_name", ["heavesim._heavesim", "heavesim._render"])
def test_the_stubs_hold_every_public_name(module_name):
    module = importlib.import_module(module_name)
    stub = stub_names(PACKAGE / (module_name.split(".")[-1] + ".pyi"))
    runtime = {n for n in vars(module) if not n.startswith("_")}
    if hasattr(module, "__version__"):
        runtime.add("__version__")
    assert set(stub) == runtime
    for name, stub_members in stub.items():
        obj = getattr(module, name)
        if stub_members is None or issubclass(obj, BaseException):
            continue  # an exception's attributes are set when it is raised
        assert stub_members == set(members(obj)), name


def test_the_package_is_marked_typed():
    assert (PACKAGE / "py.typed").is_file()
    # the stubs parse as Python
    for stub in PACKAGE.glob("*.pyi"):
        ast.parse(stub.read_text())

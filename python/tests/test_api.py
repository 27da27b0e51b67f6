"""The package's surface: version, docstrings and stubs for every public name."""

import ast
import inspect
import pathlib
import re

import manipopt
from conftest import SOURCE


def public_members(obj):
    inherited = set(dir(ValueError)) if issubclass(obj, BaseException) else set()
    for name, member in inspect.getmembers(obj):
        if not name.startswith("_") and name not in inherited:
            yield name, member


def test_version_is_the_cmake_project_version():
    cmake = (SOURCE / "CMakeLists.txt").read_text()
    version = re.search(r"project\(manipopt VERSION ([0-9.]+)", cmake).group(1)
    assert manipopt.__version__ == version


def test_every_public_name_has_a_docstring():
    assert manipopt.__doc__
    missing = []
    for name in manipopt.__all__:
        obj = getattr(manipopt, name)
        if name == "__version__":
            continue
        if not (obj.__doc__ or "").strip():
            missing.append(name)
        if inspect.isclass(obj):
            for member_name, member in public_members(obj):
                if not (getattr(member, "__doc__", "") or "").strip():
                    missing.append(f"{name}.{member_name}")
        if inspect.ismodule(obj):
            for member_name in obj.__all__:
                if not (getattr(obj, member_name).__doc__ or "").strip():
                    missing.append(f"{name}.{member_name}")
    assert not missing


def test_the_stubs_cover_the_extension():
    stub = pathlib.Path(manipopt.__file__).with_name("_manipopt.pyi")
    tree = ast.parse(stub.read_text())
    stubbed = {node.name for node in tree.body
               if isinstance(node, (ast.ClassDef, ast.FunctionDef))}
    extension = {name for name in dir(manipopt._manipopt)
                 if not name.startswith("__") and name != "_bench"}
    assert extension <= stubbed | {"__version__"}
    assert pathlib.Path(manipopt.__file__).with_name("py.typed").exists()


def test_help_explains():
    text = inspect.getdoc(manipopt.Robot.manipulability_gradient)
    assert "gradient" in text or "∂m/∂q" in text
    assert "(N, n)" in inspect.getdoc(manipopt.Robot.manipulability_gradient)

"""The type stubs (foothold/__init__.pyi) declare exactly the extension's public names."""

import ast
import pathlib

import foothold
import foothold._foothold as extension


def _stub_names():
    stub = pathlib.Path(foothold.__file__).with_name("__init__.pyi")
    tree = ast.parse(stub.read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
    return {name for name in names if not name.startswith("_")}


def _stub_members(class_name):
    stub = pathlib.Path(foothold.__file__).with_name("__init__.pyi")
    for node in ast.parse(stub.read_text()).body:
        if isinstance(node, ast.ClassDef) and node.name == class_name:
            members = set()
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    members.add(item.name)
                elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
                    members.add(item.target.id)
                elif isinstance(item, ast.Assign):
                    members.update(t.id for t in item.targets if isinstance(t, ast.Name))
            return members
    raise AssertionError(f"class {class_name} is not in the stubs")


def test_every_public_name_is_declared_and_exists():
    public = {name for name in dir(extension) if not name.startswith("_")}
    stubs = _stub_names()
    assert public - stubs == set(), "missing from __init__.pyi"
    assert stubs - public == set(), "declared in __init__.pyi but not in the module"


def test_every_class_member_is_declared_and_exists():
    for name in sorted(_stub_names()):
        value = getattr(extension, name)
        if not isinstance(value, type) or issubclass(value, BaseException):
            continue
        declared = _stub_members(name) - {"__init__", "__eq__", "__mul__", "__len__"}
        actual = {m for m in vars(value) if not m.startswith("_")}
        if hasattr(value, "__members__"):  # pybind11 enums: values and name/value
            actual = set(value.__members__) | (actual & declared)
        assert declared - actual == set(), f"{name}: declared but missing"
        assert actual - declared == set(), f"{name}: not declared in __init__.pyi"


def test_package_is_typed_and_versioned():
    assert pathlib.Path(foothold.__file__).with_name("py.typed").exists()
    assert foothold.__version__.count(".") == 2
    assert foothold.__doc__ and foothold.fit_patch.__doc__

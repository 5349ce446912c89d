"""Every public callable of the package has a docstring: the functions and
classes of each public module, and each class's public methods, properties
and operators (`__init__` included)."""
import inspect

import rigid

MODULES = [rigid, rigid.se3, rigid.so3, rigid.gaussian, rigid.solver]
# Dunders that are API (operators, construction, containers); the rest
# (`__repr__`, `__reduce__`, …) are protocol plumbing.
API_DUNDERS = {"__init__", "__add__", "__sub__", "__neg__", "__matmul__", "__call__",
               "__getitem__", "__len__", "__iter__", "__eq__"}


def _public(module):
    names = getattr(module, "__all__", None) or [n for n in dir(module) if not n.startswith("_")]
    for name in names:
        obj = getattr(module, name)
        if inspect.ismodule(obj) or not (inspect.isclass(obj) or callable(obj)):
            continue
        if getattr(obj, "__module__", "").startswith("rigid"):
            yield f"{module.__name__}.{name}", obj


def _undocumented():
    seen, missing = set(), []
    for module in MODULES:
        for name, obj in _public(module):
            if id(obj) in seen:
                continue
            seen.add(id(obj))
            if not inspect.getdoc(obj):
                missing.append(name)
            if not inspect.isclass(obj):
                continue
            for attr, value in vars(obj).items():
                if attr.startswith("_") and attr not in API_DUNDERS:
                    continue
                f = value.__func__ if isinstance(value, (staticmethod, classmethod)) else value
                if isinstance(f, property) or (callable(f) and not inspect.isclass(f)):
                    if not (f.__doc__ or "").strip():
                        missing.append(f"{name}.{attr}")
    return missing


def test_every_public_callable_has_a_docstring():
    assert _undocumented() == []

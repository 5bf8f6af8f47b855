"""Every public name of actpoly documents itself: a numpy-style docstring
naming each parameter and the return value, for functions, classes and
methods; a line for each property."""
import inspect
import re

import pytest

import actpoly
import actpoly.distributed
import actpoly.plot
from actpoly import _arguments


def public_names(module):
    return [(name, value) for name, value in vars(module).items()
            if not name.startswith("_") and not inspect.ismodule(value)]


def documented_parameters(doc):
    """The names the Parameters section describes ("a, b : type" lines)."""
    section = re.search(r"\nParameters\n-{10}\n(.*?)(\n\n[A-Z]\w+\n-+\n|\Z)", doc, re.S)
    if not section:
        return set()
    names = set()
    for line in section.group(1).splitlines():
        match = re.match(r"^(\w[\w, ]*) : ", line)
        if match:
            names.update(n.strip() for n in match.group(1).split(","))
    return names


def parameters_of(function):
    """The parameter names a call takes (self excluded)."""
    target = inspect.unwrap(function)
    if type(target).__name__ in ("builtin_function_or_method", "instancemethod"):
        return {name for overload in _arguments._signatures(target) for name, _, _ in overload}
    return {p for p in inspect.signature(function).parameters if p != "self"}


def callables():
    for module in (actpoly, actpoly.plot, actpoly.distributed):
        for name, value in public_names(module):
            if isinstance(value, type):
                for attribute, member in vars(value).items():
                    if not attribute.startswith("_") and callable(member):
                        yield f"{name}.{attribute}", member
            elif callable(value):
                yield f"{module.__name__}.{name}", value


def classes():
    return [(name, value) for name, value in public_names(actpoly) if isinstance(value, type)]


@pytest.mark.parametrize("name,function", list(callables()), ids=lambda x: x if isinstance(x, str) else "")
def test_every_public_call_documents_its_parameters_and_return_value(name, function):
    doc = inspect.getdoc(function) or ""
    missing = parameters_of(function) - documented_parameters(doc)
    assert not missing, f"{name}: parameters without a description: {sorted(missing)}"
    assert re.search(r"\nReturns\n-{7}\n\S", doc), f"{name}: no Returns section"


@pytest.mark.parametrize("name,cls", classes(), ids=lambda x: x if isinstance(x, str) else "")
def test_every_public_class_says_what_it_is_and_documents_its_constructor(name, cls):
    doc = cls.__doc__ or ""
    assert len(doc.strip()) > 20, f"{name}: no docstring"
    init = vars(cls).get("__init__")
    if type(init).__name__ == "function":  # a constructor of ours (results have none)
        missing = parameters_of(init) - documented_parameters(doc)
        assert not missing, f"{name}: constructor parameters without a description: {sorted(missing)}"
    for attribute, member in vars(cls).items():
        if isinstance(member, property) or type(member).__name__ == "property":
            assert (member.__doc__ or "").strip(), f"{name}.{attribute}: no docstring"


def test_the_checks_above_catch_an_undocumented_parameter():
    doc = "Summary.\n\nParameters\n----------\nx : float\n    The x.\n\nReturns\n-------\nfloat\n"
    assert documented_parameters(doc) == {"x"}
    assert documented_parameters(doc.replace("x : float", "x, y : float")) == {"x", "y"}
    assert documented_parameters("Summary only.") == set()


def test_there_is_something_to_check():
    names = [name for name, _ in callables()]
    assert len(names) > 40 and "actpoly.compute_fwp" in names and "Stance.feasible_forces" in names

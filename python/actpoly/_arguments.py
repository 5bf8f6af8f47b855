"""Python's own argument errors for the extension's calls.

pybind11 answers a call that matches none of a function's signatures with a
TypeError listing every signature. `explained` wraps a function or method of
the extension so that such a call raises what a Python function would: a
TypeError naming the missing or unexpected argument, or the argument whose
type is wrong, and a ValueError naming an array argument of the wrong shape.
Calls that match go straight through.
"""
import functools
import inspect
import re

import numpy as np

_MISMATCH = re.compile(r"incompatible (function|constructor) arguments")
_ARRAY = re.compile(r"numpy\.ndarray\[numpy\.float64(?:\[(\w+), (\w+)\])?")
_SCALARS = {"float": (int, float, np.integer, np.floating), "int": (int, np.integer), "bool": (bool, np.bool_),
            "str": (str,)}


def _split_top_level(text):
    """`text` split at the commas outside brackets."""
    parts, depth, start = [], 0, 0
    for i, c in enumerate(text):
        if c in "[(":
            depth += 1
        elif c in "])":
            depth -= 1
        elif c == "," and depth == 0:
            parts.append(text[start:i].strip())
            start = i + 1
    parts.append(text[start:].strip())
    return [p for p in parts if p]


def _signatures(function):
    """Each overload of a pybind11 function as [(name, annotation, default text or "")],
    read from the signature lines pybind11 writes at the top of its doc."""
    name = getattr(function, "__func__", function).__name__
    overloads = []
    for line in (function.__doc__ or "").splitlines():
        match = re.match(r"^(?:\d+\. )?" + re.escape(name) + r"\((.*)\) -> ", line)
        if not match:
            continue
        parameters = []
        for part in _split_top_level(match.group(1)):
            head, _, default = part.partition(" = ")
            parameter, _, annotation = head.partition(": ")
            if parameter in ("self", "*"):
                continue
            parameters.append((parameter, annotation, default))
        overloads.append(parameters)
    return overloads


def _shape_error(parameter, annotation, value):
    """The error a value gets for an annotation it does not fit, or None."""
    array = _ARRAY.match(annotation)
    if array:
        try:
            data = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            return TypeError(f"{parameter} must be an array of numbers, got {type(value).__name__}")
        rows, cols = array.groups() or (None, None)
        if rows is None:
            return None
        expected = [int(rows) if rows.isdigit() else None, int(cols) if cols.isdigit() else None]
        shape = data.shape if data.ndim == 2 else (data.shape + (1,) if data.ndim == 1 else data.shape)
        column = cols == "1"
        if data.ndim > 2 or (column and data.ndim == 2 and data.shape[1] != 1) or (not column and data.ndim < 1):
            return ValueError(f"{parameter} must be a {'vector' if column else 'matrix'}, got shape {data.shape}")
        for size, want in zip(shape, expected):
            if want is not None and size != want:
                wanted = f"({want},)" if column else f"({rows}, {cols})"
                return ValueError(f"{parameter} must have shape {wanted}, got {data.shape}")
        return None
    scalar = _SCALARS.get(annotation)
    if scalar and not isinstance(value, scalar):
        return TypeError(f"{parameter} must be {annotation}, got {type(value).__name__}")
    kind = annotation.rsplit(".", 1)[-1]
    if annotation.startswith("actpoly.") and kind not in {t.__name__ for t in type(value).__mro__}:
        return TypeError(f"{parameter} must be {kind}, got {type(value).__name__}")
    return None


def _explain(function, qualified, args, kwargs):
    """The Python error for a call that matched no overload, or None."""
    first = None
    for parameters in _signatures(function):
        signature = inspect.Signature([inspect.Parameter(p, inspect.Parameter.POSITIONAL_OR_KEYWORD,
                                                         default=None if has_default else inspect.Parameter.empty)
                                       for p, _, has_default in parameters])
        unexpected = [k for k in kwargs if k not in signature.parameters]
        if unexpected:  # as Python reports it: before a missing argument
            first = first or TypeError(f"{qualified}() got an unexpected keyword argument '{unexpected[0]}'")
            continue
        try:
            bound = signature.bind(*args, **kwargs)
        except TypeError as error:
            first = first or TypeError(f"{qualified}(): {error}")
            continue
        annotations = {p: a for p, a, _ in parameters}
        for parameter, value in bound.arguments.items():
            error = _shape_error(parameter, annotations[parameter], value)
            if error is not None:
                return type(error)(f"{qualified}(): {error}")
    return first


class _Default:
    """A default value shown as pybind11 wrote it."""

    def __init__(self, text):
        self.text = text

    def __repr__(self):
        return self.text


def signature(function, method=False):
    """The inspect.Signature of a pybind11 function (what help() shows):
    its parameters, or (*args, **kwargs) for an overloaded one, whose doc
    lists the overloads."""
    overloads = _signatures(function)
    if len(overloads) != 1:
        return inspect.Signature([inspect.Parameter("args", inspect.Parameter.VAR_POSITIONAL),
                                  inspect.Parameter("kwargs", inspect.Parameter.VAR_KEYWORD)])
    parameters = [inspect.Parameter("self", inspect.Parameter.POSITIONAL_OR_KEYWORD)] if method else []
    for name, _, default in overloads[0]:
        parameters.append(inspect.Parameter(name, inspect.Parameter.POSITIONAL_OR_KEYWORD,
                                            default=_Default(default) if default else inspect.Parameter.empty))
    return inspect.Signature(parameters)


def explained(function, qualified, method=False):
    """`function` (a pybind11 function, or a method when `method`) raising
    Python's own errors for calls that match no signature."""

    @functools.wraps(function)
    def call(*args, **kwargs):
        try:
            return function(*args, **kwargs)
        except TypeError as error:
            if not _MISMATCH.search(str(error)):
                raise
            explanation = _explain(function, qualified, args[1:] if method else args, kwargs)
            if explanation is None:
                raise
            raise explanation from None

    call.__signature__ = signature(function, method)
    return call


def explain_module(namespace):
    """Wraps every public function and class method of the extension in
    `namespace` (a module's globals) with `explained`."""
    for name, value in list(namespace.items()):
        if name.startswith("_"):
            continue
        if type(value).__name__ == "builtin_function_or_method":
            namespace[name] = explained(value, name)
        elif isinstance(value, type):
            for attribute, member in list(vars(value).items()):
                if type(member).__name__ == "instancemethod" and (attribute == "__init__" or
                                                                   not attribute.startswith("_")):
                    setattr(value, attribute, explained(member, f"{name}.{attribute}", method=True))

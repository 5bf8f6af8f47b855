#!/usr/bin/env python3
"""Writes docs/python_reference.md from the package's docstrings: every public
function, class, method and property of `actpoly` and `actpoly.plot`.

    PYTHONPATH=build/python python3 python/tools/reference.py docs/python_reference.md

python/tests/test_reference.py fails when the page is not what this writes.
"""
import inspect
import re
import sys

import actpoly
import actpoly.distributed
import actpoly.plot

_TYPES = [(re.compile(r", flags\.\w+\]"), "]"),
          (re.compile(r"numpy\.ndarray\[numpy\.float64\[(\w+), 1\]\]"), r"(\1,) array"),
          (re.compile(r"numpy\.ndarray\[numpy\.float64\[(\w+), (\w+)\]\]"), r"(\1, \2) array"),
          (re.compile(r"numpy\.ndarray\[(\w+)\]"), r"\1 array"),
          (re.compile(r"actpoly\._actpoly\."), ""), (re.compile(r"\bnumpy\."), "np.")]


def _readable(text):
    for pattern, replacement in _TYPES:
        text = pattern.sub(replacement, text)
    return text


def _markdown(doc):
    """A numpy-style docstring as Markdown: its sections in bold, each
    parameter a list item with its description."""
    lines, section = [], None
    doc_lines = doc.splitlines()
    for i, line in enumerate(doc_lines):
        if i + 1 < len(doc_lines) and re.fullmatch(r"-{3,}", doc_lines[i + 1]) and line.strip():
            section = line
            lines += ["", f"**{line}**", ""]
        elif re.fullmatch(r"-{3,}", line):
            continue
        elif section and line and not line.startswith(" "):
            lines.append(f"- `{line}`" if " : " not in line else f"- `{line.split(' : ')[0]}` : "
                         f"{line.split(' : ', 1)[1]}")
        elif section and line.startswith("    "):
            lines.append("  " + line.strip())
        else:
            lines.append(line)
    return "\n".join(lines)


def _entry(heading, obj, level):
    """A heading with the call's signature lines, then its docstring."""
    doc = inspect.getdoc(obj) or ""
    signatures = [line for line in doc.splitlines() if re.match(r"^(\d+\. )?\w+\(.*\) -> ", line)]
    body = "\n".join(line for line in doc.splitlines() if line not in signatures
                     and line not in ("Overloaded function.", "__init__(*args, **kwargs)")).strip()
    lines = [f"{'#' * level} {heading}", ""]
    if signatures:
        lines += ["```", *(_readable(re.sub(r"^\d+\. ", "", s)) for s in signatures), "```", ""]
    elif callable(obj) and not isinstance(obj, type):
        lines += ["```", f"{heading.rsplit('.', 1)[-1]}{inspect.signature(obj)}", "```", ""]
    return lines + [_markdown(_readable(body)), ""]


def _public(module):
    return sorted((name, value) for name, value in vars(module).items()
                  if not name.startswith("_") and not inspect.ismodule(value))


def reference():
    """The page's text."""
    lines = ["# actpoly Python reference", "",
             "Generated from the docstrings by `python/tools/reference.py`; docs/python.md is the tutorial.", ""]
    names = _public(actpoly)
    lines += ["## Functions", ""]
    for name, value in names:
        if callable(value) and not isinstance(value, type):
            lines += _entry(f"actpoly.{name}", value, 3)
    lines += ["## Classes", ""]
    for name, cls in names:
        if not isinstance(cls, type):
            continue
        lines += _entry(f"actpoly.{name}", cls, 3)
        init = vars(cls).get("__init__")
        if type(init).__name__ == "function":
            lines += ["```", *(_readable(re.sub(r"^\d+\. __init__\(self: [\w.]+(, )?", f"{name}(", s))
                               for s in (inspect.getdoc(init) or "").splitlines() if "__init__(self:" in s),
                      "```", ""]
        properties = [(attribute, member) for attribute, member in sorted(vars(cls).items())
                      if not attribute.startswith("_") and type(member).__name__ == "property"]
        if properties:
            lines += ["**Properties**", ""]
            lines += [f"- `{attribute}`: {_readable(member.__doc__ or '')}" for attribute, member in properties]
            lines.append("")
        for attribute, member in sorted(vars(cls).items()):
            if not attribute.startswith("_") and callable(member):
                lines += _entry(f"{name}.{attribute}", member, 4)
    for module, title in ((actpoly.plot, "actpoly.plot (matplotlib)"), (actpoly.distributed, "actpoly.distributed (Dask)")):
        lines += [f"## {title}", ""]
        for name, value in _public(module):
            if callable(value) and getattr(value, "__module__", "") == module.__name__:
                lines += _entry(f"{module.__name__}.{name}", value, 3)
    return re.sub(r"\n{3,}", "\n\n", "\n".join(lines)).rstrip() + "\n"


if __name__ == "__main__":
    with open(sys.argv[1], "w", encoding="utf-8") as file:
        file.write(reference())

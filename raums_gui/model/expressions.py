"""What the user types into a number or vector field, read as floats (no Qt).

One syntax for every field:

- a number is a literal or an arithmetic expression of ``+ - * / **``, parentheses, the
  constants ``pi`` (or ``π``), ``e``, ``inf`` and the functions ``sqrt sin cos tan radians
  degrees``: ``1.5``, ``-1.5e-3``, ``pi/2``, ``2*pi``, ``0.3**2/12``;
- a trailing ``deg`` (or ``°``) gives the number in degrees: ``30deg`` is read as radians;
- a decimal comma is read as a decimal point: ``0,5`` is 0.5 in a number field;
- a vector is numbers separated by ``,``, ``;`` or spaces, optionally in brackets:
  ``[0, pi/2; -1]``, ``1 2 3``. A space separates two numbers only between two operands, as in
  MATLAB: ``1 - 2`` is one number (-1), ``1 -2`` is two. When a vector's text has a ``;``, the
  entries are separated by ``;`` and spaces only and a comma between digits is a decimal comma:
  ``0,5; 1,5`` is [0.5, 1.5] (``0,5, 1,5`` would be four numbers).

Nothing is ever passed to ``eval``: the expression is parsed with :mod:`ast` and only the
operations above are evaluated.
"""
from __future__ import annotations

import ast
import math
import operator
import re
from typing import Optional

from .validation_messages import CodedValueError

_OPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
        ast.Pow: operator.pow, ast.USub: operator.neg, ast.UAdd: operator.pos}
_NAMES = {"pi": math.pi, "e": math.e, "inf": math.inf}
_FUNCS = {"sqrt": math.sqrt, "sin": math.sin, "cos": math.cos, "tan": math.tan, "radians": math.radians,
          "degrees": math.degrees}
_DEGREE_MARKS = ("deg", "°")
_DECIMAL_COMMA = re.compile(r"(?<=\d),(?=\d)")

# the tokens of a vector's text: numbers, names, the degree sign, operators, parentheses, separators
_TOKEN = re.compile(r"\s+|(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|[A-Za-z_]\w*|°|\*\*|[-+*/()]|[,;]|.")


def _evaluate(node) -> float:
    if isinstance(node, ast.Expression):
        return _evaluate(node.body)
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value, bool):
        return float(node.value)
    if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
        return _OPS[type(node.op)](_evaluate(node.left), _evaluate(node.right))
    if isinstance(node, ast.UnaryOp) and type(node.op) in _OPS:
        return _OPS[type(node.op)](_evaluate(node.operand))
    if isinstance(node, ast.Name) and node.id in _NAMES:
        return _NAMES[node.id]
    if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in _FUNCS
            and len(node.args) == 1 and not node.keywords):
        return _FUNCS[node.func.id](_evaluate(node.args[0]))
    raise ValueError


def parse_number(text: str, scale: float = 1.0) -> float:
    """The number ``text`` stands for (module docstring), times ``scale`` unless ``text`` ends in
    ``deg``: a field that shows an angle in degrees passes ``scale = pi/180`` and gets radians
    either way. ValueError (with the text in the message) when it is not one number."""
    t = _DECIMAL_COMMA.sub(".", text.strip().replace("π", "pi"))
    for mark in _DEGREE_MARKS:
        if t.endswith(mark) and t != mark:
            t, scale = t[: -len(mark)].rstrip(), math.pi / 180.0
            break
    try:
        value = float(_evaluate(ast.parse(t, mode="eval")))
    except (SyntaxError, ValueError, ZeroDivisionError, OverflowError, TypeError):
        raise CodedValueError("not-a-number", repr(text.strip())) from None
    if math.isnan(value):
        raise CodedValueError("not-a-number", repr(text.strip()))
    return value * scale


def _is_operand_end(token: str) -> bool:
    return token[0].isalnum() or token[0] in "._)°"


def _is_operand_start(tokens: list, k: int) -> bool:
    """Does the token at ``k`` begin a new number (after a space)?"""
    token = tokens[k]
    if token in _DEGREE_MARKS:
        return False  # "30 deg" is one number
    if token[0].isalnum() or token[0] in "._(π":
        return True
    # a sign glued to what follows ("1 -2"), not a binary operator with a space after it ("1 - 2")
    return token in "+-" and k + 1 < len(tokens) and not tokens[k + 1].isspace()


def split_vector(text: str) -> list[str]:
    """The texts of a vector's numbers (module docstring): ``'1 -2, pi / 2'`` ->
    ``['1', '-2', 'pi / 2']``; ``''`` -> ``[]``."""
    t = text.strip()
    if t[:1] in "[(" and t[-1:] in "])" and t[:1] + t[-1:] in ("[]", "()"):
        t = t[1:-1]
    if ";" in t:
        t = _DECIMAL_COMMA.sub(".", t)
    tokens = _TOKEN.findall(t)
    items, current, depth = [], [], 0
    for k, token in enumerate(tokens):
        if token in "()":
            depth += 1 if token == "(" else -1
        if depth == 0 and token in ",;":
            items.append("".join(current))
            current = []
            continue
        if depth == 0 and token.isspace():
            before = next((x for x in reversed(current) if not x.isspace()), None)
            after = next((j for j in range(k + 1, len(tokens)) if not tokens[j].isspace()), None)
            if before is not None and after is not None and _is_operand_end(before) \
                    and _is_operand_start(tokens, after):
                items.append("".join(current))
                current = []
                continue
        current.append(token)
    items.append("".join(current))
    items = [x.strip() for x in items]
    return [] if items == [""] else items


def parse_vector(text: str, scale: float = 1.0) -> Optional[list[float]]:
    """The numbers of ``text`` (each as :func:`parse_number` reads it, times ``scale``);
    None for an empty text. ValueError naming the bad entry."""
    items = split_vector(text)
    if not items:
        return None
    out = []
    for k, item in enumerate(items):
        if not item:
            raise CodedValueError("entry-empty", k + 1, repr(text.strip()))
        try:
            out.append(parse_number(item, scale))
        except CodedValueError as exc:
            raise CodedValueError("entry-not-a-number", k + 1, *exc.params) from None
    return out


def format_number(v) -> str:
    """The text a field shows for ``v`` (10 significant digits; '' for None)."""
    if v is None:
        return ""
    try:
        v = float(v)
    except (TypeError, ValueError):
        return str(v)
    return "0" if v == 0 else f"{v:.10g}"


def format_vector(v, scale: float = 1.0) -> str:
    """``[0.0, 1.5]`` -> ``'0, 1.5'`` (each entry divided by ``scale``); '' for None."""
    if v is None:
        return ""
    return ", ".join(format_number(float(x) / scale) for x in v)


__all__ = ["parse_number", "parse_vector", "split_vector", "format_number", "format_vector"]

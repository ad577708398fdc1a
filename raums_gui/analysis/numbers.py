"""The one way numbers are written for people to read (the application's views and tables):
significant digits, typographic minus, and rounding noise shown as 0.

A value is rounding noise when its magnitude is at most :data:`NOISE` times the largest magnitude
it is shown with (``scale``: the column, the matrix or the run it belongs to, in the same unit).
"""
from __future__ import annotations

import math

NOISE = 1e-12  # share of the scale below which a value is rounding noise (double precision, ~1e4 operations)


def is_noise(v: float, scale: float) -> bool:
    """True when ``v`` is zero or rounding noise beside values of magnitude ``scale``."""
    return v == 0 or abs(v) <= NOISE * abs(scale)


def column_scale(values) -> float:
    """The largest finite magnitude of ``values`` (0 when there is none): the scale of a column."""
    finite = [abs(float(v)) for v in values if v is not None and math.isfinite(float(v))]
    return max(finite, default=0.0)


_SUBSCRIPTS = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


def subscript(number) -> str:
    """``number`` in subscript digits (12 -> "₁₂"): the index of a joint or link in a symbol (τ₂, J₃)."""
    return str(number).translate(_SUBSCRIPTS)


def format_number(v, digits: int = 4, scale: float = 0.0, decimal: str = ".") -> str:
    """``v`` with ``digits`` significant digits ("1.234e−5" below 10⁻³ and from 10^(digits+1)),
    "0" for rounding noise beside ``scale`` (see the module docstring), "—" for None or nan,
    "∞" / "−∞"; text that is no number is returned as it is. ``decimal`` is the decimal
    separator (the GUI passes its locale's: "," in Russian)."""
    if v is None:
        return "—"
    try:
        v = float(v)
    except (TypeError, ValueError):
        return str(v)
    if math.isnan(v):
        return "—"
    if math.isinf(v):
        return "∞" if v > 0 else "−∞"
    if is_noise(v, scale):
        return "0"
    a = abs(v)
    if a >= 10 ** (digits + 1) or a < 1e-3:
        text = f"{v:.{digits - 1}e}"
        mantissa, exponent = text.split("e")
        text = f"{mantissa}e{int(exponent)}"
    else:
        text = f"{v:.{digits}g}"
    text = text.replace("-", "−")
    return text if decimal == "." else text.replace(".", decimal)


__all__ = ["NOISE", "column_scale", "format_number", "is_noise", "subscript"]

"""The error every bad input of the library raises: one line naming the parameter (or file), the value
and what is allowed."""

from typing import Any


class ScenarioError(ValueError):
    """A scenario value is invalid; the message names parameter, value and expectation."""


def one_line(exc: BaseException, limit: int = 300) -> str:
    """``exc`` as one line for a table cell or a terminal: its type, then its message with whitespace folded,
    cut at ``limit`` characters.

    Parameters
    ----------
    exc : BaseException
        The exception [-].
    limit : int, optional
        The longest line [characters].

    Returns
    -------
    str
        One line [characters].
    """
    return f"{type(exc).__name__}: {' '.join(str(exc).split())[:limit]}"


def short_repr(value: Any, limit: int = 40) -> str:
    """``repr(value)``, cut to ``limit`` characters with its length named when longer (a 400-digit integer
    stays one readable line).

    Parameters
    ----------
    value : object
        The value [-].
    limit : int, optional
        The longest text kept [characters].

    Returns
    -------
    str
        The text [characters].
    """
    text = repr(value)
    return text if len(text) <= limit else f"{text[:limit]}… ({len(text)} characters)"

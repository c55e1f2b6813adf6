"""HTML fragments for notebooks (``_repr_html_``) and the report: tables of values with units, every string escaped.

Every piece of text that reaches the markup (a name, a unit, a warning, a cell)
goes through :func:`esc` (:func:`html.escape`, quotes included), so a car called
``<script>`` shows as text.  Numbers are written with six significant digits.
"""

from __future__ import annotations

import html
from collections.abc import Iterable

import numpy as np

__all__ = ["esc", "number", "table", "card"]

#: Inline style of a card: readable in light and dark notebook themes (no colours forced).
_STYLE = "font-family:sans-serif;font-size:0.9em;line-height:1.3"


def esc(value) -> str:
    """*value* as text, HTML-escaped (``&``, ``<``, ``>``, and both quotes).

    Parameters
    ----------
    value : object
        Anything; ``str(value)`` is escaped.

    Returns
    -------
    str
    """
    return html.escape(str(value), quote=True)


def number(value, unit: str = "") -> str:
    """*value* to six significant digits, with its *unit*, escaped.

    Parameters
    ----------
    value : float or array_like
        A number, or numbers (written comma-separated).
    unit : str
        Its unit (``""`` or ``"-"`` for a pure number).

    Returns
    -------
    str
    """
    values = np.atleast_1d(np.asarray(value, dtype=float)).ravel()
    text = ", ".join(f"{v:.6g}" for v in values)
    unit = "" if unit in ("", "-", None) else f" {unit}"
    return esc(text + unit)


def table(rows: Iterable, header: Iterable | None = None, *, raw: bool = False) -> str:
    """A ``<table>`` of *rows* (each a sequence of cells), every cell escaped.

    Parameters
    ----------
    rows : iterable of sequences
        The cells, row by row.
    header : sequence, optional
        Column headings.
    raw : bool
        The cells are already HTML (made with :func:`esc` or :func:`number`):
        not escaped again.

    Returns
    -------
    str
    """
    cell = (lambda c: str(c)) if raw else esc
    out = ['<table style="border-collapse:collapse">']
    if header is not None:
        out.append("<thead><tr>" + "".join(f'<th style="text-align:left;padding:1px 8px">{esc(h)}</th>'
                                             for h in header) + "</tr></thead>")
    out.append("<tbody>")
    for row in rows:
        out.append("<tr>" + "".join(f'<td style="padding:1px 8px">{cell(c)}</td>' for c in row) + "</tr>")
    out.append("</tbody></table>")
    return "".join(out)


def card(title: str, *sections: str) -> str:
    """A notebook summary: an escaped *title* over the *sections* (HTML already).

    Parameters
    ----------
    title : str
        What the object is (escaped).
    *sections : str
        HTML fragments, e.g. from :func:`table`.

    Returns
    -------
    str
    """
    return (f'<div class="suspension-ss" style="{_STYLE}"><strong>{esc(title)}</strong>'
            + "".join(f"<div>{s}</div>" for s in sections) + "</div>")

"""The HTML report of a scenario: one self-contained page with the inputs, the numbers, the figures, the warnings.

The page needs nothing beside itself: the figures are PNG files embedded as
``data:image/png;base64`` URIs, the style is inline, there is no script and no
link to fetch.  Every string that comes from the user or the run (names,
units, paths, warnings, parameter values) is escaped with :func:`html.escape`.
"""

from __future__ import annotations

import base64
from collections.abc import Mapping

from .. import _html
from .figures import check_result, figures

__all__ = ["html_report", "FIGURE_CAPTIONS"]

#: The caption of each figure of :func:`~suspension_ss.report.figures.figures`, by file name.
FIGURE_CAPTIONS = {
    "mode_shapes.png": "Mode shapes (each normalised to a largest entry of 1)",
    "time.png": "Time response over the road",
    "transmissibility.png": "Transmissibility magnitude against frequency",
    "sweep.png": "Design sweep: each metric against the swept parameter",
}

_CSS = """
body { font-family: sans-serif; max-width: 60em; margin: 2em auto; padding: 0 1em; color: #222; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; border-bottom: 1px solid #ccc; margin-top: 1.6em; }
h3 { font-size: 1.05em; } table { border-collapse: collapse; } td, th { padding: 2px 10px; text-align: left; }
tbody tr:nth-child(odd) { background: #f4f4f4; } td.num { font-variant-numeric: tabular-nums; }
figure { margin: 1em 0; } figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #555; } .warning { color: #8a4b00; } code { font-size: 0.95em; }
"""


def _value(value) -> str:
    """A scenario input as HTML: a string with units as written, numbers to six digits, lists comma-separated."""
    if isinstance(value, str):
        return _html.esc(value)
    if isinstance(value, bool):
        return _html.esc(str(value).lower())
    if isinstance(value, (list, tuple)):
        return ", ".join(_value(v) for v in value)
    if isinstance(value, (int, float)):
        return _html.esc(repr(value))
    return _html.esc(value)


def _inputs(inputs: Mapping) -> str:
    parts = []
    for name, values in inputs.items():
        if not isinstance(values, Mapping):
            continue
        rows = [(_html.esc(k), _value(v)) for k, v in values.items()]
        body = _html.table(rows, ("key", "value"), raw=True) if rows else "<p>(defaults)</p>"
        parts.append(f"<h3>[{_html.esc(name)}]</h3>{body}")
    return "".join(parts)


def _figures(result) -> str:
    parts = []
    for name, png in figures(result).items():
        data = base64.b64encode(png).decode("ascii")
        caption = FIGURE_CAPTIONS.get(name, name)
        parts.append(f'<figure><img src="data:image/png;base64,{data}" alt="{_html.esc(caption)}">'
                     f"<figcaption>{_html.esc(caption)} (<code>{_html.esc(name)}</code>)</figcaption></figure>")
    return "".join(parts) or "<p>No figure: the analyses run draw none.</p>"


def html_report(result) -> str:
    """The report of a scenario's results as one self-contained HTML page.

    Parameters
    ----------
    result : ScenarioResult
        From :meth:`Scenario.run`.

    Returns
    -------
    str
        An HTML5 document: the study (file, sha256, analyses), its inputs
        (every table resolved, with units), the key numbers with their units,
        the labels, every warning of the run, the figures embedded as PNG data
        URIs, and the versions it was computed with.

    Raises
    ------
    ParameterTypeError
        If *result* is not a ScenarioResult.

    Examples
    --------
    >>> import suspension_ss as ss
    >>> result = ss.Scenario.from_dict({"vehicle": {"model": "quarter_car", "preset": "mini_baja"},
    ...                                 "road": {"type": "flat"}, "run": {"analyses": ["modes"]}}).run()
    >>> page = result.to_html()
    >>> page.startswith("<!DOCTYPE html>") and "data:image/png;base64," in page
    True
    """
    sc = check_result(result).scenario
    summary = result.summary()
    study = [("name", _html.esc(sc.name)), ("file", _html.esc(sc.absolute_path or sc.path)),
             ("sha256", f"<code>{_html.esc(sc.sha256)}</code>"), ("analyses", _html.esc(", ".join(sc.analyses))),
             ("model", _html.esc(sc.model_kind))]
    grid = summary["grid"]
    time, freq = grid["time"], grid["frequency"]
    study.append(("time grid", _html.esc(f"{time['samples']} samples, dt = {time['dt']!r} s, "
                                         f"0 to {time['end']!r} s")))
    study.append(("frequency grid", _html.esc(f"{freq['points']} points, {freq['spacing']}, "
                                              f"{freq['f_min']!r} to {freq['f_max']!r} Hz")))
    scalars = [(_html.esc(k), f'<span class="num">{_html.number(s.value, s.unit)}</span>', _html.esc(s.description))
               for k, s in result.scalars.items()]
    labels = [(_html.esc(k), _html.esc(v)) for k, v in result.labels.items()]
    warned = ("".join(f'<li class="warning"><strong>{_html.esc(w.category)}</strong>: {_html.esc(w.message)}</li>'
                      for w in result.warnings))
    versions = [(_html.esc(k), _html.esc(v)) for k, v in result.versions.items()]
    description = f"<p>{_html.esc(sc.description)}</p>" if sc.description else ""
    return "".join([
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>{_html.esc(sc.name)} - suspension_ss report</title><style>{_CSS}</style></head><body>",
        f"<h1>{_html.esc(sc.name)}</h1>{description}",
        "<h2>Study</h2>", _html.table(study, raw=True),
        "<h2>Results</h2>", _html.table(scalars, ("quantity", "value", "what it is"), raw=True),
        (_html.table(labels, ("label", "value"), raw=True) if labels else ""),
        "<h2>Warnings</h2>", f"<ul>{warned}</ul>" if warned else "<p>None: the run raised no warning.</p>",
        "<h2>Figures</h2>", _figures(result),
        "<h2>Inputs</h2>", "<p>Every input resolved, with its unit (as <code>summary.json</code> records them under "
        "<code>\"inputs\"</code>).</p>", _inputs(sc.inputs),
        "<h2>Versions</h2>", _html.table(versions, ("software", "version"), raw=True),
        f"<p><small>Written by suspension_ss {_html.esc(result.version)}.</small></p>",
        "</body></html>\n",
    ])

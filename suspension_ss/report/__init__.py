"""Reports to share: a scenario's results as one self-contained HTML page, and its PNG figures.

:func:`html_report` (also :meth:`ScenarioResult.to_html`, and ``suspension-ss run
FILE -o DIR --report``) returns the page: the study's inputs, the key numbers
with units, the figures embedded as PNG data URIs, the warnings and the versions.
:func:`figures` draws the figures (matplotlib's Agg backend) with the package's plots.
"""

from .figures import figures
from .html import FIGURE_CAPTIONS, html_report

__all__ = ["figures", "html_report", "FIGURE_CAPTIONS"]

"""The paper's figures and checks: Figure 9 (shock extension over the bumps) and exceedance."""

from .figure9 import Exceedance, exceedance, paper_figure9

__all__ = ["Exceedance", "exceedance", "paper_figure9"]

"""Plotting, apart from computing: every function takes ``ax=None`` and returns the axes or figure.

matplotlib is imported inside the functions, never at package import.
"""

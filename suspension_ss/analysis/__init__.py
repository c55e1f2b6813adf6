"""Analyses built on the models and solvers: frequency responses, periodic responses, ride metrics."""

from .. import _cache

# before any module of this package imports numba: compiled kernels go to a user cache, not site-packages
_cache.configure()

"""Unit-free numerical core on SI floats: second-order forms, FOH recursion, convolution kernels."""

from .. import _cache

# before any module of this package imports numba: compiled kernels go to a user cache, not site-packages
_cache.configure()

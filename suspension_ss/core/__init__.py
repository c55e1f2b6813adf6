"""Unit-free numerical core on SI floats: second-order forms, FOH recursion, convolution kernels."""

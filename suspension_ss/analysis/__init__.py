"""Analyses built on the models and solvers: frequency responses, periodic responses, ride metrics."""

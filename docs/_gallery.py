"""Helpers of docs/conf.py, importable by name (Sphinx caches its configuration by pickling)."""

import atexit
import shutil
import tempfile

OUTPUT = tempfile.mkdtemp(prefix="suspension_ss_docs_")  # where the examples' --output-dir files go
atexit.register(shutil.rmtree, OUTPUT, ignore_errors=True)  # and gone when the build ends


def reset_argv(gallery_conf, script_vars):
    """Command-line arguments of each gallery script: write its files outside the source tree."""
    return ["--output-dir", OUTPUT]


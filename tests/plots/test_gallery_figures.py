"""The gallery's figures say what they mean: the chosen design on its front, text inside, labels apart.

Each check reads the drawn figure (the renderer's bounding boxes, in pixels)
of the scripts the documentation runs: tutorial 2 (modal vs full state),
tutorial 3 (tuning) and the gallery's ``examples/tune_damping.py`` at its
small size.  Bounding boxes are compared exactly: the renderer places text on
whole pixels, and a box one pixel out of the figure is a clipped letter.
"""

import itertools
import os
import runpy
import sys
from pathlib import Path

import matplotlib.pyplot as plt
from matplotlib.backends.backend_agg import FigureCanvasAgg
import numpy as np
import pytest

import suspension_ss as ss
from suspension_ss.plots._labels import unit_words
from suspension_ss.plots.sweeps import carpet
from suspension_ss.sweeps import sweep

ROOT = Path(__file__).resolve().parents[2]
SCRIPTS = {
    "tutorial 2": ROOT / "docs" / "tutorials" / "plot_02_modal_vs_full_state.py",
    "tutorial 3": ROOT / "docs" / "tutorials" / "plot_03_tune_damping.py",
    "tune_damping": ROOT / "examples" / "tune_damping.py",
}


def _run(path, tmp_path):
    """Run a gallery script as the docs build does; return its globals and the figures it drew."""
    plt.close("all")  # a fresh numbering: the script's figures are all those open after it
    argv, small = sys.argv, os.environ.get("SUSPENSION_SS_EXAMPLE_SMALL")
    sys.argv = [str(path), "--output-dir", str(tmp_path)]
    os.environ["SUSPENSION_SS_EXAMPLE_SMALL"] = "1"
    try:
        namespace = runpy.run_path(str(path), run_name="__main__")
    finally:
        sys.argv = argv
        if small is None:
            os.environ.pop("SUSPENSION_SS_EXAMPLE_SMALL")
        else:
            os.environ["SUSPENSION_SS_EXAMPLE_SMALL"] = small
    return namespace, [plt.figure(n) for n in plt.get_fignums()]


def _renderer(fig):
    """*fig* drawn (its layout, constrained or tight, as saved) and its renderer.

    A new Agg canvas each time: pyplot leaves a closed figure (the next script's
    ``matplotlib.use`` closes them all) with a bare canvas that cannot draw.
    """
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    return canvas.get_renderer()


@pytest.fixture(scope="module")
def gallery(tmp_path_factory):
    return {name: _run(path, tmp_path_factory.mktemp(name.replace(" ", "_"))) for name, path in SCRIPTS.items()}


def _texts(fig):
    """Every piece of text of *fig* that is drawn: titles, axis labels, annotations, legends, figure texts."""
    out = [t for t in fig.texts if t.get_visible()]
    for ax in fig.axes:
        out += [ax.title, ax._left_title, ax._right_title, ax.xaxis.label, ax.yaxis.label]
        out += list(ax.texts)
        legend = ax.get_legend()
        if legend is not None:
            out += list(legend.get_texts())
    return [t for t in out if t.get_text() and t.get_visible()]


def test_tutorial_3_chosen_design_is_on_its_pareto_front(gallery):
    namespace, _ = gallery["tutorial 3"]
    ds, chosen, limit = namespace["ds"], namespace["chosen"], namespace["LIMIT"]
    a_w, load = ds["a_w"].values.ravel(), ds["tire_load_rms"].values.ravel()
    ca, cl = float(chosen["a_w"]), float(chosen["tire_load_rms"])
    # dominance by brute force over all 48 designs (independent of pareto_front): no design is at least as
    # good on both metrics and better on one
    dominated = (a_w <= ca) & (load <= cl) & ((a_w < ca) | (load < cl))
    assert not dominated.any()
    # the stated rule: within the limit, and no design within the limit is more comfortable
    assert cl <= limit
    assert ca == a_w[load <= limit].min()


@pytest.mark.parametrize("name", list(SCRIPTS))
def test_every_text_lies_inside_its_figure(gallery, name):
    _, figures = gallery[name]
    assert figures
    for fig in figures:
        renderer = _renderer(fig)
        frame = fig.bbox
        for text in _texts(fig):
            box = text.get_window_extent(renderer)
            inside = (box.x0 >= frame.x0 and box.x1 <= frame.x1 and box.y0 >= frame.y0 and box.y1 <= frame.y1)
            assert inside, f"{name}: {text.get_text()!r} at {box.extents} outside the figure {frame.extents}"


@pytest.mark.parametrize("name", ["tutorial 3", "tune_damping"])
def test_carpet_line_labels_do_not_overlap(gallery, name):
    _, figures = gallery[name]
    carpets = [ax for fig in figures for ax in fig.axes if ax.get_title().startswith("lines of constant")]
    assert carpets
    for ax in carpets:
        renderer = _renderer(ax.figure)
        boxes = [t.get_window_extent(renderer) for t in ax.texts]
        assert len(boxes) >= 4  # most lines keep their label
        frame = ax.get_window_extent(renderer)
        for box in boxes:
            assert frame.x0 <= box.x0 and box.x1 <= frame.x1 and frame.y0 <= box.y0 and box.y1 <= frame.y1
        for a, b in itertools.combinations(boxes, 2):
            assert not a.overlaps(b), (a.extents, b.extents)


@pytest.mark.parametrize("name", list(SCRIPTS))
def test_labels_are_words_with_units_as_words(gallery, name):
    _, figures = gallery[name]
    for fig in figures:
        for text in _texts(fig) + [ax.yaxis.label for ax in fig.axes]:  # colour bars are axes too
            assert "a w" not in text.get_text()
            assert " * " not in text.get_text()
            assert "**" not in text.get_text()


def test_the_gallery_carpet_says_what_it_shows(gallery):
    _, figures = gallery["tune_damping"]
    left, right = figures[0].axes[:2]
    assert right.get_title() == "ISO 2631-1 Wk-weighted r.m.s. body acceleration"  # the metric's long name
    assert right.get_ylabel() == "shock damping [N s/m]"
    assert right.get_xlabel() == "shock stiffness [lbf/in]"
    assert left.get_title() == "lines of constant shock damping (solid) and of constant shock stiffness (dashed)"
    assert {t.get_text().split(" ", 1)[1] for t in left.texts} == {"N s/m", "lbf/in"}


@pytest.mark.parametrize(("pint", "words"), [("N * s / m", "N s/m"), ("lbf / in", "lbf/in"), ("m / s ** 2", "m/s^2"),
                                             ("kg * m ** 2", "kg m^2"), ("1 / s", "1/s"), ("", ""), ("m", "m")])
def test_unit_words(pint, words):
    assert unit_words(pint) == words


def test_declutter_removes_overlapping_line_labels():
    # 12 x 12 designs in a narrow range: the lines' ends crowd, so some labels must go
    base = ss.QuarterCar.mini_baja().replace(linkage=None, zeta=None)
    road = ss.ISO8608Road("C", seed=1)
    ds = sweep(base.replace, {"suspension_damping": np.linspace(900, 1100, 12),
                              "suspension_stiffness": np.linspace(11e3, 12e3, 12)},
               road=road, speed=10.0, metrics=["a_w", "tire_load_rms"], domain="spectral", progress=False)
    ax = carpet(ds, x="a_w", y="tire_load_rms")
    renderer = _renderer(ax.figure)
    boxes = [t.get_window_extent(renderer) for t in ax.texts]
    assert 0 < len(boxes) < 24
    for a, b in itertools.combinations(boxes, 2):
        assert not a.overlaps(b)

"""``import suspension_ss`` is light, and every public name still resolves (issue 18, item 5)."""

import subprocess
import sys

import suspension_ss

#: Modules that take seconds to import; none is needed to import the package or answer --version.
HEAVY = ("numba", "scipy", "matplotlib", "numpy", "control", "xarray", "pandas", "pint")

LOADED = f"import sys; print(sorted({{m.split('.')[0] for m in sys.modules}} & set({HEAVY!r})))"


def _loaded(code: str) -> str:
    done = subprocess.run([sys.executable, "-c", f"{code}; {LOADED}"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout.strip().splitlines()


def test_import_loads_no_numerics():
    assert _loaded("import suspension_ss") == ["[]"]


def test_every_public_name_resolves():
    assert set(suspension_ss._WHERE) == set(suspension_ss.__all__) - {
        n for n in suspension_ss.__all__ if n in vars(suspension_ss.errors)}
    for name in suspension_ss.__all__:
        assert getattr(suspension_ss, name) is not None, name
    assert set(suspension_ss.__all__) <= set(dir(suspension_ss))
    assert suspension_ss.simulate is suspension_ss.solvers.simulate
    assert suspension_ss.iso2631.__name__ == "suspension_ss.analysis.iso2631"


def test_star_import_sees_every_name():
    namespace = {}
    exec("from suspension_ss import *", namespace)  # noqa: S102 - the statement under test
    assert set(suspension_ss.__all__) <= set(namespace)


def test_subpackages_resolve_as_attributes():
    # as when the package imported everything at once: ``ss.roads.SineBumpTrain`` (the README) works cold
    code = ("import suspension_ss as ss; print(ss.roads.SineBumpTrain.__name__, ss.solvers.__name__, "
            "ss.vehicles.quarter_car.__name__)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["SineBumpTrain", "suspension_ss.solvers",
                                   "suspension_ss.vehicles.quarter_car"]


def test_unknown_name_is_an_attribute_error():
    try:
        suspension_ss.no_such_name  # noqa: B018
    except AttributeError as err:
        assert "no_such_name" in str(err)
    else:
        raise AssertionError("suspension_ss.no_such_name resolved")

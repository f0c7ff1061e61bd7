"""The numpydoc docstrings of the top-level functions: their sections are there and their Examples run.

Each function listed in ``DOCUMENTED`` has a docstring with Parameters (where it takes any), Returns
and Examples sections, parsed by numpydoc's own parser (what the book renders), and the Examples are
run with the standard :mod:`doctest` module: the printed output must match what the docstring shows
(rounded values, so the same on every machine). A function joins the list once its docstring is
written; the rest of ``ritzedu.__all__``'s functions still have the short form.
"""

import doctest
import inspect

import pytest

numpydoc = pytest.importorskip("numpydoc.docscrape")

import ritzedu as rz  # noqa: E402

#: functions of ritzedu.__all__ whose docstrings have the full numpydoc sections
DOCUMENTED = [
    "load", "loads", "dumps", "save", "examples",
    "rpm", "hz", "rad_per_s", "assemble", "modal", "campbell", "find_critical_speeds", "stability",
    "unbalance_response", "mode_shape", "mode_shapes", "critical_mode_shapes", "critical_speeds_with_errors",
    "critical_speed_sensitivity", "onset_speed_sensitivity", "sensitivity", "stability_map", "assemble_fem",
    "run_up_response", "convergence_study", "rezoning_study", "coordinate_study", "study",
]

#: documented the same way, but whose Examples are skipped: they need a slow optional import (ROSS)
SECTIONS_ONLY = ["from_ross"]

FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def test_documented_names_are_public_functions():
    missing = [n for n in DOCUMENTED + SECTIONS_ONLY if n not in rz.__all__ or not inspect.isfunction(getattr(rz, n))]
    assert not missing, f"not top-level functions of ritzedu.__all__: {missing}"


@pytest.mark.parametrize("name", DOCUMENTED)
def test_examples_run(name):
    func = getattr(rz, name)
    tests = [t for t in doctest.DocTestFinder(recurse=False).find(func, name, globs={}) if t.examples]
    assert tests, f"{name}: no doctest examples found in its docstring"
    report = []
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    for test in tests:
        runner.run(test, out=report.append)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{name}: {result.failed} of {result.attempted} examples failed:\n" + "".join(report)


@pytest.mark.parametrize("name", DOCUMENTED + SECTIONS_ONLY)
def test_numpydoc_sections(name):
    func = getattr(rz, name)
    doc = numpydoc.FunctionDoc(func)
    takes_arguments = any(p.kind is not p.VAR_KEYWORD for p in inspect.signature(func).parameters.values())
    missing = [section for section in ("Summary", "Parameters", "Returns", "Examples")
               if not doc[section] and (section != "Parameters" or takes_arguments)]
    assert not missing, f"{name}: its docstring has no {', '.join(missing)} section"
    if takes_arguments:
        documented = {n.strip() for p in doc["Parameters"] for n in p.name.split(",")}
        named = {p.name for p in inspect.signature(func).parameters.values() if p.kind is not p.VAR_KEYWORD}
        assert named <= documented, f"{name}: parameters not documented: {sorted(named - documented)}"

"""The numpydoc docstrings of the public API: their sections are there and every Examples section runs.

* Every Examples section of the public API (each module the API reference documents, found by
  :mod:`doctest`'s finder: module, function, class and method docstrings) is run with the standard
  :mod:`doctest` module: the printed output must match what the docstring shows (rounded values, so
  the same on every machine). The reference of each shown value is the code itself at the time of
  writing; what the test guards is that the book's examples run as printed.
* Each function listed in ``DOCUMENTED`` has a docstring with Parameters (where it takes any), Returns
  and Examples sections, parsed by numpydoc's own parser (what the book renders).
* Every public class (``ritzedu.__all__``'s classes, the result classes the reference lists and the
  classes of the modules it documents whole, such as the explorers) has
  Parameters/Attributes entries whose type slot holds a type (a few words) and whose description is
  in the description slot (the book shows the type slot in italics beside the name); each class of
  ``DOCUMENTED_CLASSES`` also has Parameters or Attributes, See Also and Examples sections.
* Every public method of those classes (and of :class:`ritzedu.results.Result`, whose ``table``,
  ``to_dict`` and ``plot`` every result has) that takes arguments besides ``self`` has a Parameters
  section naming each of them, and every one that returns a value, like every top-level, plotting
  and widget function, has a Returns section (``METHOD_EXEMPTIONS`` lists the exceptions, each with
  its reason).
* Every public function of every module the API reference documents whole (``WHOLE_MODULES``: units,
  the model schema, bases, bearings, registry, errors, results, widgets, plotting, exercises,
  testing, validation), every public method of their public classes, and every top-level function
  has a docstring (inherited for an override, as autodoc shows it), a Parameters section naming
  each argument (a ``**name`` that only refuses keywords excepted) and a Returns section when it
  returns a value (``MEMBER_EXEMPTIONS`` lists the exceptions, each with its reason).
"""

import ast
import doctest
import importlib
import inspect
import textwrap
import re
import sys
from pathlib import Path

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

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "docs" / "_ext"))
import rz_api  # noqa: E402  the book's own list of what the API reference documents

#: doctests skipped by name: they need a slow optional import (ROSS)
SKIPPED_EXAMPLES = {"ritzedu.model.ross.from_ross"}

#: modules whose docstrings are in the book: those the API pages walk, and the ones on its own
EXAMPLE_MODULES = sorted({m.__name__ for m in rz_api._modules()} | {"ritzedu", "ritzedu.exercises"})


def _public_classes():
    named = [f"ritzedu.{n}" for n in rz_api.public_names() if inspect.isclass(getattr(rz, n))]
    found = {}
    for q in named + rz_api.result_classes() + rz_api.RECORDS:
        module, _, name = q.rpartition(".")
        obj = getattr(importlib.import_module(module), name)
        found.setdefault(f"{obj.__module__}.{obj.__qualname__}", obj)
    return found


PUBLIC_CLASSES = _public_classes()

#: classes whose docstrings have the full numpydoc sections (Parameters or Attributes, See Also, Examples)
DOCUMENTED_CLASSES = [
    "ritzedu.analysis.campbell.CampbellResult", "ritzedu.analysis.critical.CriticalSpeeds",
    "ritzedu.analysis.modal.ModalResult", "ritzedu.analysis.modes.ModeShape",
    "ritzedu.analysis.stability.StabilityResult", "ritzedu.assembly.system.RitzSystem",
    "ritzedu.bases.base.Basis", "ritzedu.bases.base.BasisFamily", "ritzedu.bearings.base.BearingModel",
    "ritzedu.bearings.base.Parameter", "ritzedu.model.rotor.Bearing", "ritzedu.model.rotor.Disk",
    "ritzedu.model.rotor.EndSupport", "ritzedu.model.rotor.Rotor", "ritzedu.model.rotor.Scales",
    "ritzedu.model.rotor.Shaft", "ritzedu.model.rotor.Supports", "ritzedu.model.sections.Layer",
    "ritzedu.model.sections.Section", "ritzedu.response.forcing.Unbalance",
    "ritzedu.response.unbalance.UnbalanceResponse", "ritzedu.studies.sensitivity.SensitivityResult",
    "ritzedu.studies.speeds.SpeedSensitivity", "ritzedu.studies.study.StudyResult",
    "ritzedu.analysis.stability.StabilityMap", "ritzedu.response.transient.TransientResult",
    "ritzedu.convergence.coordinates.CoordinateStudy", "ritzedu.convergence.compare.ErrorComparison",
    "ritzedu.fem.convergence.FEMConvergence", "ritzedu.convergence.study.ConvergenceResult",
    "ritzedu.validation.ValidationReport",
]


def _run(tests, label):
    report = []
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    for test in tests:
        runner.run(test, out=report.append)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{label}: {result.failed} of {result.attempted} examples failed:\n" + "".join(report)


def _examples():
    found = {}
    for module in EXAMPLE_MODULES:
        for test in doctest.DocTestFinder().find(importlib.import_module(module), module, globs={}):
            if test.examples and test.name not in SKIPPED_EXAMPLES:
                found.setdefault(test.name, test)  # a name re-exported by a package: run once
    return found


EXAMPLES = _examples()


def test_examples_are_found():
    # the finder sees the function examples (a broken walk would make the test below vacuous)
    assert {"ritzedu.analysis.modal.modal", "ritzedu.analysis.campbell.CampbellResult"} <= set(EXAMPLES)


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_every_example_of_the_api_runs(name):
    _run([EXAMPLES[name]], name)


#: a type slot: a few words of names and literals, shapes in parentheses not counted
#: (``ndarray of complex, shape (s, b), or None``)
_TYPE_WORDS = 8


def _whole_module_classes():
    """The public classes of the modules the reference documents whole (the explorers, the contract
    classes, Verdict, Key, ...), by where they are defined: their pages show their entries too."""
    import ritzedu.exercises  # noqa: F401  (in the book, not walked by rz_api)

    found = {}
    for module_name in sorted({m for group in rz_api.GROUPS for m in group[3]} | {"ritzedu.exercises"}):
        module = importlib.import_module(module_name)
        names = getattr(module, "__all__", None) or [n for n in vars(module) if not n.startswith("_")]
        for name in names:
            obj = getattr(module, name)
            if inspect.isclass(obj) and obj.__module__.startswith("ritzedu"):
                found.setdefault(f"{obj.__module__}.{obj.__qualname__}", obj)
    return found


ENTRY_CLASSES = dict(_whole_module_classes(), **PUBLIC_CLASSES)


@pytest.mark.parametrize("qualname", sorted(ENTRY_CLASSES))
def test_class_entries_have_a_type_and_a_description(qualname):
    doc = numpydoc.ClassDoc(ENTRY_CLASSES[qualname], config={"show_class_members": False})
    wrong = [f"{section} {p.name!r}: type {p.type!r}" + ("" if p.desc else ", no description")
             for section in ("Parameters", "Attributes") for p in doc[section]
             if not p.desc or len(re.sub(r"\([^)]*\)", "", p.type).split()) > _TYPE_WORDS
             or re.search(r"[.;]\s|->", p.type)]
    assert not wrong, (f"{qualname}: an entry's description sits in its type slot (write 'name : type' "
                       "then the description indented below it): " + "; ".join(wrong))


@pytest.mark.parametrize("qualname", DOCUMENTED_CLASSES)
def test_class_sections(qualname):
    doc = numpydoc.ClassDoc(PUBLIC_CLASSES[qualname], config={"show_class_members": False})
    missing = [s for s in ("Summary", "See Also", "Examples") if not doc[s]]
    if not doc["Parameters"] and not doc["Attributes"]:
        missing.append("Parameters or Attributes")
    assert not missing, f"{qualname}: its docstring has no {', '.join(missing)} section"


def test_documented_classes_are_public():
    assert not set(DOCUMENTED_CLASSES) - set(PUBLIC_CLASSES)


def test_documented_names_are_public_functions():
    missing = [n for n in DOCUMENTED + SECTIONS_ONLY if n not in rz.__all__ or not inspect.isfunction(getattr(rz, n))]
    assert not missing, f"not top-level functions of ritzedu.__all__: {missing}"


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


def _plot_and_widget_functions():
    import ritzedu.plotting
    import ritzedu.widgets

    return {f"{mod.__name__}.{n}": getattr(mod, n) for mod in (ritzedu.plotting, ritzedu.widgets)
            for n in mod.__all__ if inspect.isfunction(getattr(mod, n))}


PLOT_AND_WIDGET_FUNCTIONS = _plot_and_widget_functions()


@pytest.mark.parametrize("name", sorted(PLOT_AND_WIDGET_FUNCTIONS))
def test_plotting_and_widget_functions_have_numpydoc_sections(name):
    func = PLOT_AND_WIDGET_FUNCTIONS[name]
    doc = numpydoc.FunctionDoc(func)
    missing = [section for section in ("Summary", "Parameters", "Returns") if not doc[section]]
    assert not missing, f"{name}: its docstring has no {', '.join(missing)} section"
    documented = {n.strip().lstrip("*") for p in doc["Parameters"] for n in p.name.split(",")}
    named = {p.name for p in inspect.signature(func).parameters.values()}
    assert named <= documented, f"{name}: parameters not documented: {sorted(named - documented)}"


def test_every_public_method_and_property_of_a_public_class_has_a_docstring():
    # autodoc leaves out a member without a docstring: on the book's class pages it would not exist
    missing = []
    for qualname, cls in PUBLIC_CLASSES.items():
        for name, member in vars(cls).items():
            if name.startswith("_"):
                continue
            func = member.__func__ if isinstance(member, (classmethod, staticmethod)) else member
            if (inspect.isfunction(func) or isinstance(func, property)) and not inspect.getdoc(func):
                missing.append(f"{qualname}.{name}")
    assert not missing, f"public members without a docstring: {missing}"


#: public methods exempt from the Parameters/Returns check, each with the reason. Dunder and
#: underscore methods are not collected at all: the book leaves them out of the class pages.
METHOD_EXEMPTIONS = {}


def _public_methods():
    """``"module.Class.method" -> function`` for the public methods defined on the public classes."""
    from ritzedu.results import Result

    classes = dict(PUBLIC_CLASSES, **{"ritzedu.results.Result": Result})
    found = {}
    for qualname, cls in classes.items():
        for name, member in vars(cls).items():
            func = member.__func__ if isinstance(member, (classmethod, staticmethod)) else member
            if not name.startswith("_") and inspect.isfunction(func):
                found[f"{qualname}.{name}"] = func
    return found


PUBLIC_METHODS = _public_methods()


def _arguments(func):
    """The parameters a caller passes: all but the bound ``self`` / ``cls``."""
    params = list(inspect.signature(func).parameters.values())
    return [p for p in params if not (p is params[0] and p.name in ("self", "cls"))]


def _returns_a_value(func):
    """True when ``func`` returns something other than None: a ``return <value>`` in its own body
    (not in a nested function), or, for an abstract method without a body, a return annotation
    other than None."""
    tree = ast.parse(textwrap.dedent(inspect.getsource(func))).body[0]
    todo, returns = list(tree.body), []
    while todo:
        node = todo.pop()
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda, ast.ClassDef)):
            continue
        if isinstance(node, ast.Return) and node.value is not None and not (
                isinstance(node.value, ast.Constant) and node.value.value is None):
            returns.append(node)
        todo.extend(ast.iter_child_nodes(node))
    if returns:
        return True
    annotation = tree.returns
    return annotation is not None and not (isinstance(annotation, ast.Constant) and annotation.value is None) \
        and all(isinstance(n, ast.Expr) for n in tree.body)  # a body of only a docstring: abstract


def test_the_method_check_sees_the_methods():
    # not vacuous: the collection holds the methods the reference shows, and the return detection
    # tells a method that returns a value from one that only raises
    assert len(PUBLIC_METHODS) > 100
    assert {"ritzedu.assembly.system.RitzSystem.leading", "ritzedu.bearings.base.BearingModel.from_si",
            "ritzedu.results.Result.table"} <= set(PUBLIC_METHODS)
    assert _returns_a_value(PUBLIC_METHODS["ritzedu.assembly.system.RitzSystem.leading"])
    assert _returns_a_value(PUBLIC_METHODS["ritzedu.bearings.base.BearingModel.coefficients"])  # abstract
    assert not _returns_a_value(PUBLIC_METHODS["ritzedu.assembly.system.RitzSystem.check_hierarchical"])
    assert not set(METHOD_EXEMPTIONS) - set(PUBLIC_METHODS), "exemptions of methods that do not exist"


def _assert_parameters_and_returns(qualname, func, arguments):
    """Parameters names each of ``arguments`` (when there are any); Returns (or Yields) is there when
    ``func`` returns a value."""
    doc = numpydoc.FunctionDoc(func)
    problems = []
    if arguments and not doc["Parameters"]:
        problems.append("no Parameters section (it takes " + ", ".join(p.name for p in arguments) + ")")
    elif arguments:
        documented = {n.strip().lstrip("*") for p in doc["Parameters"] for n in p.name.split(",")}
        missing = [p.name for p in arguments if p.name not in documented]
        if missing:
            problems.append(f"Parameters does not name {missing}")
    if _returns_a_value(func) and not doc["Returns"] and not doc["Yields"]:
        problems.append("no Returns section (it returns a value)")
    assert not problems, f"{qualname}: " + "; ".join(problems)


@pytest.mark.parametrize("qualname", sorted(set(PUBLIC_METHODS) - set(METHOD_EXEMPTIONS)))
def test_every_public_method_has_parameters_and_returns(qualname):
    func = PUBLIC_METHODS[qualname]
    _assert_parameters_and_returns(qualname, func, _arguments(func))


def _public_functions():
    found = {f"ritzedu.{n}": getattr(rz, n) for n in rz.__all__ if inspect.isfunction(getattr(rz, n))}
    return dict(found, **PLOT_AND_WIDGET_FUNCTIONS)


PUBLIC_FUNCTIONS = _public_functions()


@pytest.mark.parametrize("name", sorted(PUBLIC_FUNCTIONS))
def test_every_public_function_that_returns_a_value_has_returns(name):
    func = inspect.unwrap(PUBLIC_FUNCTIONS[name])
    if _returns_a_value(func):
        assert numpydoc.FunctionDoc(PUBLIC_FUNCTIONS[name])["Returns"], f"{name}: no Returns section"


# -- every function and method of the modules the reference documents whole -------------------------------
#: the modules whose pages list every public member (``GROUPS``' modules, and the exercises' checks)
WHOLE_MODULES = sorted({m for group in rz_api.GROUPS for m in group[3]} | {"ritzedu.exercises"})

#: functions and methods of those modules exempt from the Parameters/Returns check, each with the
#: reason (none at present: every one has its sections)
MEMBER_EXEMPTIONS = {}


def _module_members(module):
    """The public members autodoc's ``automodule :members:`` lists: ``__all__``, else what the module defines."""
    names = getattr(module, "__all__", None)
    if names is None:
        names = [n for n, obj in vars(module).items()
                 if not n.startswith("_") and getattr(obj, "__module__", None) == module.__name__]
    return {n: getattr(module, n) for n in names}


def _whole_module_callables():
    """``"module.name" -> function`` and ``"module.Class.method" -> function`` for every public function
    (a decorated one unwrapped: ``functools.lru_cache``) and every public method of every public class of
    :data:`WHOLE_MODULES`, and every top-level function of ``ritzedu.__all__``."""
    found = {}
    for module_name in WHOLE_MODULES:
        for name, obj in _module_members(importlib.import_module(module_name)).items():
            func = inspect.unwrap(obj) if callable(obj) and not inspect.isclass(obj) else obj
            if inspect.isfunction(func):
                found[f"{module_name}.{name}"] = func
            elif inspect.isclass(obj):
                for attr, member in vars(obj).items():
                    method = member.__func__ if isinstance(member, (classmethod, staticmethod)) else member
                    if not attr.startswith("_") and inspect.isfunction(method):
                        found[f"{module_name}.{name}.{attr}"] = method
    for name, func in PUBLIC_FUNCTIONS.items():
        found.setdefault(name, inspect.unwrap(func))
    return found


WHOLE_MODULE_CALLABLES = _whole_module_callables()


def test_the_whole_module_check_sees_the_members():
    # not vacuous: the walk finds the helpers, the contract checks, the widget hooks, a cached function
    # and an inherited-docstring override, and every exemption names a member that exists
    assert len(WHOLE_MODULE_CALLABLES) > 150
    assert {"ritzedu.units.resolve", "ritzedu.testing.check_family", "ritzedu.testing.check_bearing_model",
            "ritzedu.widgets.Explorer.compute", "ritzedu.exercises.lesson_rotor", "ritzedu.registry.Entry.load",
            "ritzedu.widgets.ModeExplorer.compute", "ritzedu.results.jsonable",
            "ritzedu.model.schema.keys", "ritzedu.rpm"} <= set(WHOLE_MODULE_CALLABLES)
    assert not set(MEMBER_EXEMPTIONS) - set(WHOLE_MODULE_CALLABLES), "exemptions of members that do not exist"
    assert {"ritzedu.widgets.campbell.CampbellExplorer", "ritzedu.widgets.base.Explorer",
            "ritzedu.exercises.Verdict", "ritzedu.model.schema.Key"} <= set(ENTRY_CLASSES)
    # the signature guard is told from a real **kwargs: assemble's **unknown only refuses, set's are controls
    assert _refused_keywords(WHOLE_MODULE_CALLABLES["ritzedu.assemble"]) == "unknown"
    assert _refused_keywords(WHOLE_MODULE_CALLABLES["ritzedu.widgets.Explorer.set"]) is None


def _refused_keywords(func):
    """The ``**name`` of ``func`` when it only guards the signature: every use of it is
    ``check_keywords(name)`` with no allowed keywords (each keyword refused with a message naming the
    function), so there is no parameter behind it to document."""
    params = [p for p in inspect.signature(func).parameters.values() if p.kind is p.VAR_KEYWORD]
    if not params:
        return None
    name = params[0].name
    tree = ast.parse(textwrap.dedent(inspect.getsource(func))).body[0]
    guards = [n for n in ast.walk(tree) if isinstance(n, ast.Call) and getattr(n.func, "id", None) == "check_keywords"
              and len(n.args) == 1 and not n.keywords and getattr(n.args[0], "id", None) == name]
    uses = [n for n in ast.walk(tree) if isinstance(n, ast.Name) and n.id == name]
    return name if guards and len(uses) == len(guards) else None


@pytest.mark.parametrize("qualname", sorted(set(WHOLE_MODULE_CALLABLES) - set(MEMBER_EXEMPTIONS)))
def test_every_function_and_method_of_the_reference_has_its_sections(qualname):
    # an override without a docstring of its own inherits its base's (inspect.getdoc, as autodoc does)
    func = WHOLE_MODULE_CALLABLES[qualname]
    if not inspect.getdoc(func):
        pytest.fail(f"{qualname}: no docstring (autodoc leaves it out of the book)")
    is_method = "." in func.__qualname__
    arguments = _arguments(func) if is_method else list(inspect.signature(func).parameters.values())
    _assert_parameters_and_returns(qualname, func, [p for p in arguments if p.name != _refused_keywords(func)])

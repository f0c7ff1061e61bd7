"""Sphinx configuration for the ritzedu course book.

Build (warnings are errors):  python -m sphinx -W -b html docs docs/_build/html
The lessons are taken from ../lessons/*.ipynb, executed during the build and cached
(jupyter-cache in docs/_build/.jupyter_cache), so a second build only re-runs changed lessons.
"""

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))
# the lessons and the API examples run on one BLAS thread: the matrices are small and the machine shared
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
# the lesson kernels inherit this environment and must draw with the inline backend (a test run
# sets MPLBACKEND=Agg, which would leave every lesson page without its figures)
os.environ.pop("MPLBACKEND", None)

import warnings  # noqa: E402

import ritzedu  # noqa: E402

# numpydoc parses each docstring once more for the signature, before our docstring hooks (rz_api)
# have turned "Attributes (arrays read-only)" into a plain section header; it only grumbles then
warnings.filterwarnings("ignore", message="potentially wrong underline length", category=UserWarning)

project = "ritzedu"
author = "the ritzedu authors"
copyright = "2026, the ritzedu authors"
release = ritzedu.__version__
version = release

extensions = [
    "myst_nb",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx-mathjax-offline",  # the MathJax 3.2.2 files are copied into _static: no CDN
    "numpydoc",
    "sphinx_copybutton",
    "rz_lessons",     # copies ../lessons/*.ipynb in, with a download/open note on top
    "rz_api",         # writes api/generated.md from ritzedu.__all__
    "rz_links",       # "docs/theory/matrices.md" and "Eq. (4.1)" in docstrings become links
    "rz_cli",         # .. ritzedu-cli:: renders every sub-command's help from the parser
    "rz_schema",      # .. ritzedu-model-schema:: renders ritzedu.model.schema
    "rz_validation",  # .. ritzedu-validation:: runs the validation cases the tests check
    "rz_bench",       # .. ritzedu-benchmarks:: each benchmark's docstring and its recorded output
]

source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}
exclude_patterns = ["_build", "**.ipynb_checkpoints", "README.md", "benchmarks/results"]
templates_path = ["_templates"]

# MyST: $$ ... $$ (label) numbered equations, {eq} references, dollar math, colon fences
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_dmath_double_inline = True
myst_heading_anchors = 3
math_number_all = False
math_eqref_format = "({number})"
math_numfig = True
numfig = True
numfig_secnum_depth = 1  # equations (4.3): page 4 of the numbered theory part, third equation

# myst-nb: execute the lessons, cached between builds
nb_execution_mode = "cache"
nb_execution_cache_path = str(HERE / "_build" / ".jupyter_cache")
nb_execution_timeout = 180
nb_execution_raise_on_error = True
nb_execution_show_tb = True
nb_merge_streams = True
nb_execution_excludepatterns = []
# no CDN in the book: myst-nb would load require.js and the widget manager from unpkg/cdnjs for the
# explorers; instead each explorer's output carries a static figure (ritzedu.widgets.base.Explorer
# puts a text/html <figure> in its bundle) and the html builder never picks the live widget view
nb_ipywidgets_js = {}
nb_mime_priority_overrides = [("html", "application/vnd.jupyter.widget-view+json", None),
                              ("html", "application/vnd.jupyter.widget-state+json", None),
                              # sympy's expressions (lesson 13) as formulas typeset by MathJax, not as
                              # the PNG that IPython renders beside them (unreadable when shrunk)
                              ("html", "text/latex", 45)]

# API reference
autosummary_generate = True
autosummary_imported_members = True
# module pages leave out what the top-level list already documents (no duplicate descriptions)
autosummary_context = {"toplevel": sorted(n for n in ritzedu.__all__ if not n.startswith("_"))}
# no "inherited-members" key: under Sphinx 9 a default of False overrides the class template's
# :inherited-members: (the result classes would not show the table()/plot() they inherit)
autodoc_default_options = {"members": True}
autodoc_typehints = "none"
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_validation_checks = set()
numpydoc_xref_param_type = False

html_theme = "pydata_sphinx_theme"
html_title = f"ritzedu {release}"  # the version in every page's title and in the navbar
# no repository icon: the project has no public address; the install page says where it comes from
html_theme_options = {
    "logo": {"text": f"ritzedu {release}"},
    "navigation_depth": 3,
    "show_toc_level": 2,
    "secondary_sidebar_items": ["page-toc"],
}
html_static_path = ["_static"]
html_css_files = ["rz.css"]  # wide display equations scroll sideways instead of being clipped
copybutton_prompt_text = r">>> |\.\.\. |\$ "
copybutton_prompt_is_regexp = True

# every cross-reference must resolve (-W makes a dangling one an error). No intersphinx: the book
# builds without a network and the standard library's, numpy's and matplotlib's inventories are
# not packaged for an offline build, so the few external names (the base classes show-inheritance
# prints) are listed here, each as what it is; every ritzedu name resolves (rz_links finds an
# object documented under another name than the one a docstring writes).
nitpicky = True
nitpick_ignore = [
    # external bases of ritzedu classes, from the standard library (no offline inventory)
    ("py:class", "abc.ABC"),
    ("py:class", "collections.abc.Sequence"),
    ("py:class", "collections.abc.Mapping"),
    ("py:class", "Exception"),
    ("py:class", "UserWarning"),
    ("py:class", "ValueError"),
    ("py:class", "TypeError"),
    ("py:class", "KeyError"),
    ("py:class", "LookupError"),
    ("py:class", "RuntimeError"),
    # internal mixins that show-inheritance prints as bases; their members are on the class pages
    # (inherited-members), and the mixins themselves are not part of the API
    ("py:class", "ritzedu.response._fields.SampledFields"),
    ("py:class", "ritzedu.analysis.eigen.EigenvalueQuantities"),
    ("py:class", "ritzedu.assembly.state_space.StateSpace"),
]
nitpick_ignore_regex = [
    # numpy, matplotlib, pandas, scipy, ipywidgets names in signatures and bases (no offline inventory)
    ("py:.*", r"(numpy|np|matplotlib|pandas|scipy|ipywidgets|traitlets)\..*"),
]
# primes (kappa', v') and quoted TOML values must stay as typed
smartquotes = False
suppress_warnings = ["myst.header"]

"""Interactive explorers for the lessons (ipywidgets 8 + matplotlib).

Imported only when used: ``import ritzedu`` does not load ipywidgets or
matplotlib. Every explorer subclasses :class:`~ritzedu.widgets.base.Explorer`
(state in the object, updates in place, errors shown in its output area); each
lives in its own module (``campbell.py``; later ``modes.py``, ``unbalance.py``,
``convergence.py``).

Explorers: :class:`CampbellExplorer` (critical speed map, Fig. 3, and Table 1).
"""

from .base import Explorer
from .campbell import CampbellExplorer, campbell_explorer

__all__ = ["Explorer", "CampbellExplorer", "campbell_explorer"]

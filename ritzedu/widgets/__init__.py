"""Interactive explorers for the lessons (ipywidgets 8 + matplotlib).

Imported only when used: ``import ritzedu`` does not load ipywidgets or
matplotlib. Every explorer subclasses :class:`~ritzedu.widgets.base.Explorer`
(state in the object, updates in place, errors shown in its output area); each
lives in its own module (``campbell.py``, ``modes.py``, ``unbalance.py``,
``convergence.py``).

Explorers: :class:`CampbellExplorer` (critical speed map, Fig. 3, and Table 1),
:class:`ModeExplorer` (whirl ellipses along x and orbits, Figs. 6-8),
:class:`UnbalanceExplorer` (unbalance response, Fig. 9) and
:class:`ConvergenceExplorer` (critical speeds against N, Fig. 4).
"""

from .base import Explorer
from .campbell import CampbellExplorer, campbell_explorer
from .convergence import ConvergenceExplorer, convergence_explorer
from .modes import ModeExplorer, mode_explorer
from .unbalance import UnbalanceExplorer, unbalance_explorer

__all__ = ["Explorer", "CampbellExplorer", "campbell_explorer", "ModeExplorer", "mode_explorer",
           "UnbalanceExplorer", "unbalance_explorer", "ConvergenceExplorer", "convergence_explorer"]

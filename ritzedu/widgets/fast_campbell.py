"""The Campbell explorer's fast sweep, computed by the core in :mod:`ritzedu.analysis.reduced`
(reduced diagram, full-model critical speeds); re-exported here for the explorers."""

from ..analysis.reduced import CampbellSweep, ReducedModel, sweep

__all__ = ["ReducedModel", "CampbellSweep", "sweep"]

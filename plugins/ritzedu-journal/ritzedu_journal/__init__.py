"""ritzedu-journal: a short plain journal bearing for ritzedu (an example plugin).

The model is registered in the entry-point group ``ritzedu.bearings`` under the
name ``short-journal`` (see this distribution's ``pyproject.toml``)::

    [[bearings]]
    x = 0.0
    model = "short-journal"
    diameter = ...   # and length, clearance, viscosity, load (see ShortJournal)

The physics lives in :mod:`ritzedu_journal.short_bearing` as plain functions;
:class:`ShortJournal` binds them to ritzedu's :class:`~ritzedu.bearings.BearingModel`.
"""

from .model import ShortJournal
from .short_bearing import (attitude_angle, eccentricity_ratio, load_frame_coefficients,
                            sommerfeld_number)

__all__ = ["ShortJournal", "attitude_angle", "eccentricity_ratio", "load_frame_coefficients",
           "sommerfeld_number"]
__version__ = "0.1.0"

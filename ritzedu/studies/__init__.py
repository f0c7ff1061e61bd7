"""Parameter studies and uncertainty: sensitivities from one solve, sampled studies, executors.

* :func:`sensitivity` - d lambda_j/dp of every mode from the left and right eigenvectors;
  :func:`critical_speed_sensitivity`, :func:`onset_speed_sensitivity` - of the speeds.
* :func:`study` - a grid, Monte Carlo or Latin-hypercube study: one row per sample in a
  pandas DataFrame, serially, on a process pool or on a Dask cluster.

pandas, tqdm and dask are imported only when a study runs.
"""

from .sensitivity import SensitivityResult, sensitivity
from .sampling import StudyError
from .speeds import SpeedSensitivity, critical_speed_sensitivity, onset_speed_sensitivity
from .study import StudyResult, study

__all__ = ["study", "StudyResult", "StudyError", "sensitivity", "SensitivityResult", "critical_speed_sensitivity", "onset_speed_sensitivity",
           "SpeedSensitivity"]

"""What every hidden test uses: converted values, strict comparisons, rotors the student never sees.

Rules the hidden tests follow (issue: grading happens outside the student's kernel):

* they call the student's functions on inputs built here (other rotors, speeds, bases, N), never on
  objects the student passes in;
* every value is converted before it is compared (``float``, ``int``, ``np.array(..., dtype=float)``),
  so an object that claims to equal everything, or a subclass of float, scores nothing;
* the failure message says what failed, never the value expected (it reaches the student as feedback).
"""

import math
import operator

import numpy as np


class Wrong(AssertionError):
    """The answer is wrong (the message names the input, not the expected value)."""


def number(value, what: str) -> float:
    """``value`` as a plain finite float (bools and non-numbers are wrong)."""
    if isinstance(value, (bool, np.bool_)) or value is None or value is Ellipsis:
        raise Wrong(f"{what} should be a number, not {type(value).__name__}")
    try:
        result = float(value)
    except (TypeError, ValueError):
        raise Wrong(f"{what} should be a number, not {type(value).__name__}") from None
    if not math.isfinite(result):
        raise Wrong(f"{what} is not finite")
    return result


def integer(value, what: str) -> int:
    """``value`` as a plain int (an integral float such as 14.0 is accepted)."""
    if isinstance(value, (bool, np.bool_)):
        raise Wrong(f"{what} should be an integer, not a bool")
    try:
        return operator.index(value)
    except TypeError:
        pass
    result = number(value, what)
    if result != int(result):
        raise Wrong(f"{what} should be an integer")
    return int(result)


def array(value, what: str, shape=None, dtype=float) -> np.ndarray:
    """``value`` as a new plain ndarray of ``dtype`` (a copy: no subclass, no object dtype)."""
    if value is None or value is Ellipsis:
        raise Wrong(f"{what} should be an array of numbers, not {value!r}")
    try:
        result = np.array(value, dtype=dtype)
    except (TypeError, ValueError):
        raise Wrong(f"{what} should be an array of numbers, not {type(value).__name__}") from None
    if shape is not None and result.shape != tuple(shape):
        raise Wrong(f"{what} has shape {result.shape}, expected {tuple(shape)}")
    if not np.all(np.isfinite(result)):
        raise Wrong(f"{what} contains inf or nan")
    return result


def agree(got, want, what: str, rtol: float = 1e-8, atol: float = 0.0) -> None:
    """``got`` (converted) equals ``want`` within ``atol + rtol |want|`` entrywise."""
    want = np.array(want, dtype=complex if np.iscomplexobj(want) else float)
    got = array(got, what, shape=want.shape, dtype=want.dtype)
    if not bool(np.all(np.abs(got - want) <= atol + rtol * np.abs(want))):
        raise Wrong(f"{what} is not right (tolerance rtol={rtol:g}, atol={atol:g})")


def check(condition, message: str) -> None:
    if not condition:
        raise Wrong(message)


def call(function, *args, what: str = "your function"):
    """Call the student's function; anything it raises is a wrong answer that names the call."""
    if function is Ellipsis or not callable(function):
        raise Wrong(f"{what} should be a function")
    try:
        return function(*args)
    except Exception as err:  # the student's code failed on the test's input
        raise Wrong(f"{what} raised {type(err).__name__} on a test input") from None


def hidden_rotors():
    """Three rotors built here, unlike the lesson's and the self-checks' rotors.

    Each is the paper's Fig. 2 rotor with other parameters: (a) a heavier disk inboard on stiff,
    lightly damped, anisotropic bearings; (b) a light disk on soft cross-coupled bearings; (c) the disk
    at the free end, the bearings swapped in stiffness, a thicker shaft.
    """
    from ritzedu.model import load
    from ritzedu.model.edit import with_parameters

    base = load("lee2002")
    designs = (
        ({"disks[0].mass_ratio": 0.62, "disks[0].x": 0.71, "shaft.kappa_prime": 2100.0},
         ((900.0, 0.0, 0.0, 1250.0, 1.7, 2.2), (760.0, 0.0, 0.0, 1100.0, 2.4, 1.9))),
        ({"disks[0].mass_ratio": 0.22, "disks[0].x": 0.93, "disks[0].polar_gyration": 0.05},
         ((250.0, 40.0, -40.0, 380.0, 6.0, 6.5), (330.0, -25.0, 25.0, 300.0, 4.1, 3.3))),
        ({"disks[0].x": 1.0, "shaft.radius": 0.031, "disks[0].transverse_gyration": 0.06},
         ((651.9, 0.0, 0.0, 407.4, 3.0, 3.0), (407.4, 0.0, 0.0, 651.9, 3.0, 3.0))),
    )
    rotors = []
    for values, bearings in designs:
        rotor = with_parameters(base, values)
        for i, (kyy, kyz, kzy, kzz, cyy, czz) in enumerate(bearings):
            rotor = rotor.with_bearing(i, kyy=kyy, kyz=kyz, kzy=kzy, kzz=kzz, cyy=cyy, czz=czz)
        rotors.append(rotor)
    return rotors

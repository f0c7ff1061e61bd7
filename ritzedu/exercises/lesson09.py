"""Checks of lesson 09 (unbalance response, Eqs. 34-38, Fig. 9): the student's functions on the check's inputs.

Feedback only (grading happens elsewhere). Exercise 1 compares the student's direct solve with the modal
route of ``rz.unbalance_response``; exercise 2 verifies the defining property of the answer (enough modes
at k, not enough at every smaller candidate) on a second rotor; exercise 3 builds its own explorer.
"""

import functools

import numpy as np

from . import call, close, exercise, lesson_rotor, number, require, second_rotor

GRID = "0:50:6"                   # the speeds of exercise 2
CANDIDATES = (4, 8, 12, 16, 20)   # the k of exercise 2


@functools.lru_cache(maxsize=None)
def _case(which, terms=10):
    from ritzedu.assembly import assemble
    from ritzedu.response import Unbalance, unbalance_vector

    rotor = lesson_rotor() if which == "lesson" else second_rotor()
    system = assemble(rotor, "free-free-eb", terms)
    unbalance = Unbalance.on_disk(rotor, 0, eccentricity=1e-3)
    return system, unbalance, unbalance_vector(system, [unbalance])


@exercise(1)
def ex1(disk_amplitude):
    """|v(x)| by the student's direct solve against the modal route, two rotors, two speeds, two stations."""
    from ritzedu.response import unbalance_response

    for which in ("lesson", "second"):
        system, unbalance, Q0 = _case(which)
        for speed in (4.18, 17.3):
            response = unbalance_response(system, [speed], unbalances=[unbalance], method="modal")
            for x in (unbalance.x, 0.25):
                got = call(disk_amplitude, system, Q0, speed, x, name="disk_amplitude")
                close(got, response.magnitude(x, "v")[0],
                      f"disk_amplitude on the {which} rotor at speed {speed:g}, x = {x:g}", rtol=1e-7)
    return "the direct route needs one linear solve per speed, no eigenproblem."


@functools.lru_cache(maxsize=None)
def _worst(k):
    from ritzedu.response import unbalance_response

    system, unbalance, _ = _case("second", 6)
    return unbalance_response(system, GRID, unbalances=[unbalance], method="modal", modes=k).truncation_error.max()


@exercise(2)
def ex2(smallest_k):
    """On a second rotor: the answer is enough (error below the tolerance) and no smaller candidate is."""
    system, unbalance, _ = _case("second", 6)
    for tolerance in (0.1, 6e-5, 1e-5):   # answers 8, 16 and None on this rotor
        got = call(smallest_k, system, unbalance, tolerance, name="smallest_k", allow_none=True)
        where = f"on the check's rotor, smallest_k(system, unbalance, {tolerance:g})"
        if got is None:
            require(_worst(CANDIDATES[-1]) >= tolerance, f"{where} is None, but one of the k is enough")
            continue
        k = number(got, where)
        require(k in CANDIDATES, f"{where} should be one of {CANDIDATES} (or None)")
        require(_worst(int(k)) < tolerance, f"{where} is too small: with k = {int(k)} the truncation error "
                                            "exceeds the tolerance at some speed")
        smaller = [c for c in CANDIDATES if c < k and _worst(c) < tolerance]
        require(not smaller, f"{where} is too large: a smaller k is already enough")
    return "the dropped high modes' static part is what the truncation misses."


@exercise(3)
def ex3(peaks_at):
    """On an explorer of the check's (second rotor): 1 % damping at x, and the peaks of rz.unbalance_response."""
    from ritzedu.response import unbalance_response
    from ritzedu.widgets import UnbalanceExplorer

    system, unbalance, _ = _case("second", 8)
    explorer = UnbalanceExplorer(system, max_speed=50.0, count=101)
    for x in (0.4, 0.7):
        got = call(peaks_at, explorer, x, name="peaks_at")
        values = explorer.values()
        require(np.isclose(values["damping_scale"], 0.01) and np.isclose(values["at"], x),
                f"on the check's explorer, peaks_at(explorer, {x}) leaves it at damping scale "
                f"{values['damping_scale']:.3g} and x = {values['at']:.3g}; use explorer.set(damping_scale=0.01, at=x)")
        ref = unbalance_response(system, (0.0, 50.0), unbalances=[unbalance], damping_scale=0.01, at=x, coarse=101)
        close(got, [p.speed for p in ref.peaks["v"]], f"peaks_at(explorer, {x}) on the check's rotor", rtol=1e-8)
    return "the explorer shows rz.unbalance_response at the chosen x."

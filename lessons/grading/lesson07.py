from .common import *  # noqa: F401,F403
# Hidden tests of lesson 07 (convergence and basis families): the student's functions on the test's inputs.
#
# References: exercise 1 runs on convergence studies whose errors the test chooses (real ConvergenceResult
# objects: nan entries, errors that dip below the tolerance and rise again, uneven N, a second family),
# the expected N counted here from the definition; exercise 2 solves the clamped-free shafts of the test
# (legendre, N = 8, as the prompt fixes) with rz.modal; exercise 3 builds its own explorer on another
# rotor and compares the row the student returns with a direct Campbell solve at that N.

import numpy as np


def _study(terms, errors):
    """A ConvergenceResult whose relative errors are ``errors`` (dict family -> (t, c), nan: not found)."""
    import ritzedu as rz
    from ritzedu.convergence.study import ConvergenceResult

    reference = np.array([4.0, 9.0, 23.0])
    speeds = {name: reference * (1.0 + np.asarray(e, dtype=float)) for name, e in errors.items()}
    whirl = {name: np.full(np.shape(e), "forward", dtype=object) for name, e in errors.items()}
    logdec = {name: np.full(np.shape(e), 0.1) for name, e in errors.items()}
    return ConvergenceResult(rz.load("lee2002"), tuple(errors), terms, speeds, logdec, whirl, reference,
                             reference, {})


def _stays(terms, errors, tolerance):
    """The definition: the first N from which the largest error (nan: not converged) stays below tolerance."""
    largest = [np.inf if np.any(np.isnan(row)) else max(row) for row in errors]
    for i, n in enumerate(terms):
        if all(e < tolerance for e in largest[i:]):
            return int(n)
    return None


_NAN = float("nan")
_CASES = (
    ((3, 4, 6, 9, 13, 18), {
        "smooth-a": [[0.2, 0.05, 0.1], [3e-2, _NAN, 9e-3], [8e-4, 6e-3, 4e-4], [2e-4, 7e-5, 4e-3],
                     [5e-5, 3e-6, 1e-5], [6e-6, 2e-6, 9e-7]],
        "patchy-b": [[4e-3, 1e-3, 2e-3], [6e-4, 7e-4, 5e-5], [2e-3, 1e-5, 1e-5], [9e-5, 3e-5, 4e-6],
                     [7e-5, 2e-6, 3e-6], [3e-5, 1e-6, 2e-7]]},
     (("smooth-a", 5e-3), ("smooth-a", 7e-3), ("smooth-a", 6e-5), ("smooth-a", 1e-7), ("patchy-b", 1e-2), ("patchy-b", 1.5e-3),
      ("patchy-b", 8e-5))),
    ((5, 10, 15), {"three": [[_NAN, 1e-2, 1e-2], [3e-3, 1e-3, 2e-3], [1e-3, 4e-3, 5e-4]]},
     (("three", 5e-3), ("three", 2e-2), ("three", 1e-3))),
)


def ex1(terms_to_stay):
    for terms, errors, asked in _CASES:
        study = _study(terms, errors)
        for name, tolerance in asked:
            want = _stays(terms, errors[name], tolerance)
            got = call(terms_to_stay, study, name, tolerance, what="terms_to_stay")
            what = f"terms_to_stay on a study of the test's ({name!r}, tolerance {tolerance:g})"
            if want is None:
                check(got is None, f"{what} is not right")
            else:
                check(got is not None, f"{what} is None, but the errors do stay below the tolerance from some N")
                check(integer(got, what) == want, f"{what} is not right")


def ex2(cantilever_frequency):
    import ritzedu as rz

    for kappa_prime, radius in ((1800.0, 0.03), (450.0, 0.06), (5200.0, 0.015)):
        shaft = rz.Shaft(kappa_prime, radius)
        cantilever = rz.Rotor(shaft, supports=rz.Supports("clamped", "free"), name="test cantilever")
        want = rz.modal(rz.assemble(cantilever, "legendre", 8), speed=0.0).frequencies[0]
        got = call(cantilever_frequency, shaft, what="cantilever_frequency")
        agree(number(got, "cantilever_frequency"), want,
              f"cantilever_frequency for a shaft of the test's (kappa' = {kappa_prime:g}, r = {radius:g})",
              rtol=1e-7)


def ex3(explorer_speeds):
    import ritzedu as rz

    rotor = hidden_rotors()[1]
    start = rz.campbell(rz.assemble(rotor, "free-free-eb", 8), max_speed=50.0, count=26).critical_speeds()
    explorer = rz.widgets.ConvergenceExplorer(rotor, bases=("free-free-eb",), terms=(4, 6), count=26,
                                              reference=start)
    for n in (8, 6):
        got = call(explorer_speeds, explorer, n, what="explorer_speeds")
        values = explorer.values()
        check(tuple(values["bases"]) == ("legendre",) and tuple(values["terms"]) == (4, n),
              f"explorer_speeds(explorer, {n}) should leave the explorer on legendre alone for N = 4..{n}")
        direct = rz.campbell(rz.assemble(rotor, "legendre", n), max_speed=50.0, count=26).critical_speeds().speeds
        got = array(got, f"explorer_speeds(explorer, {n}) on a rotor of the test's")
        check(got.shape == (direct.size,), f"explorer_speeds(explorer, {n}) should give one speed per critical "
                                           "speed found at that N")
        agree(np.sort(got), np.sort(direct), f"explorer_speeds(explorer, {n}) on a rotor of the test's", rtol=1e-8)

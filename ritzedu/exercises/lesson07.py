"""Checks of lesson 07 (convergence and basis families, Fig. 5): the student's functions on the check's inputs.

Feedback only (grading happens elsewhere). Exercise 1 runs on convergence studies whose errors the check
chose (answers from the study's own ``terms_to_reach``); exercise 2 compares with the lowest root of the
generalized eigenproblem K q = omega^2 M q of the same Ritz model (scipy, not ``rz.modal``); exercise 3
builds its own explorer on a second rotor and solves the asked N directly.
"""

import numpy as np

from . import call, close, exercise, number, require, second_rotor


def _study(errors):
    """A real ConvergenceResult with the relative errors the check chose (rows: N, columns: speeds)."""
    from ritzedu.convergence.study import ConvergenceResult
    from ritzedu.model import load

    reference = np.array([3.0, 8.0])
    errors = np.asarray(errors, dtype=float)
    return ConvergenceResult(load("lee2002"), ("made-up",), [3, 5, 7, 9, 11], {"made-up": reference * (1 + errors)},
                             {"made-up": np.full(errors.shape, 0.1)},
                             {"made-up": np.full(errors.shape, "forward", dtype=object)}, reference, reference, {})


# the largest error per N: 1e-1, 5e-4 (a dip), 3e-3, nan (a speed not found), 1e-5
_MADE_UP = [[1e-1, 2e-2], [5e-4, 2e-4], [3e-3, 1e-4], [8e-5, np.nan], [1e-5, 9e-6]]
_RISING = [[2e-2, 4e-3], [6e-3, 1e-3], [2e-3, 7e-4], [4e-4, 9e-4], [3e-4, 1e-4]]


@exercise(1)
def ex1(terms_to_stay):
    """The first N from which every error stays below the tolerance, on studies the check made up."""
    for label, errors in (("dips below and rises again, one speed missing at N = 9", _MADE_UP),
                          ("falls steadily", _RISING)):
        study = _study(errors)
        for tol in (1e-3, 0.2, 5e-3, 1e-6, 8e-4):
            want = study.terms_to_reach("made-up", tol)
            got = call(terms_to_stay, study, "made-up", tol, name="terms_to_stay", allow_none=True)
            where = f"on a study the check made up (its errors {label}), terms_to_stay(study, 'made-up', {tol:g})"
            if want is None:
                require(got is None, f"{where} is off: on this study the errors never stay below {tol:g} "
                                     "(the prompt says what to return then)")
                continue
            require(got is not None, f"{where} is None, but the errors do stay below {tol:g} from some N")
            got = number(got, where)
            require(got in study.terms, f"{where} should be one of study.terms")
            require(int(got) <= want, f"{where} is too large: the errors already stay below {tol:g} earlier "
                                      "(a missing speed, nan, counts as not converged)")
            require(int(got) >= want, f"{where} is too small: the errors must *stay* below {tol:g} for every "
                                      "larger N, and a missing speed (nan) counts as not converged")
    return "rezoning answers when the answer stops moving, not how far it is from the truth."


def _lowest_root(shaft):
    from scipy.linalg import eigh

    from ritzedu.assembly import assemble
    from ritzedu.model import Rotor, Supports

    ends = Supports("clamped", "free")
    system = assemble(Rotor(shaft, supports=ends, name="check cantilever"), "legendre", 8)
    return float(np.sqrt(eigh(system.K(0.0), system.M, eigvals_only=True)[0]))


@exercise(2)
def ex2(cantilever_frequency):
    """The student's cantilever frequency for two shafts, against the lowest root of K q = omega^2 M q."""
    from ritzedu.model import Shaft

    for shaft in (Shaft(2738.0, 0.02499), Shaft(300.0, 0.08)):
        got = call(cantilever_frequency, shaft, name="cantilever_frequency")
        close(got, _lowest_root(shaft), f"cantilever_frequency(Shaft({shaft.kappa_prime}, {shaft.radius})) "
                                        "(the prompt fixes legendre and N = 8)", rtol=1e-6)
    return "shear and rotary inertia lower the stubby shaft's frequency below the Euler-Bernoulli value."


@exercise(3)
def ex3(explorer_speeds):
    """On an explorer of the check's (second rotor): legendre alone for N = 4..n, and the row at N = n."""
    from ritzedu.analysis import campbell
    from ritzedu.assembly import assemble
    from ritzedu.widgets import ConvergenceExplorer

    rotor, n = second_rotor(), 8
    direct = campbell(assemble(rotor, "legendre", n), max_speed=50.0, count=26).critical_speeds()
    explorer = ConvergenceExplorer(rotor, bases=("free-free-eb",), terms=(4, 6), count=26, reference=direct)
    got = call(explorer_speeds, explorer, n, name="explorer_speeds")
    values = explorer.values()
    require(tuple(values["bases"]) == ("legendre",), f"on the check's explorer, explorer_speeds(explorer, {n}) "
                                                      f"leaves it showing {tuple(values['bases'])}, not legendre alone")
    require(tuple(values["terms"]) == (4, n), f"on the check's explorer, explorer_speeds(explorer, {n}) leaves "
                                              f"the N range at {tuple(values['terms'])}, not (4, {n})")
    close(np.sort(np.asarray(got, dtype=float)), direct.speeds,
                f"explorer_speeds(explorer, {n}) on the check's rotor (sorted, against a direct N = {n} run)")
    return "the explorer runs the same study as rz.convergence_study."

"""Checks of lesson 07 (convergence and basis families, Fig. 5): the student's functions on other inputs."""

import numpy as np

from . import call, close, exercise, require


class _Study:
    """A stand-in for a ConvergenceResult with errors the check chooses (rows: N, columns: speeds)."""

    def __init__(self, terms, errors):
        self.terms, self._errors = np.asarray(terms), {"made-up": np.asarray(errors, dtype=float)}
        self.bases = ("made-up",)

    def errors(self, basis):
        return self._errors[basis]


# the largest error per N: 1e-1, 5e-4 (a dip), 3e-3, 3e-4, 1e-5
_MADE_UP = _Study([3, 5, 7, 9, 11], [[1e-1, 2e-2], [5e-4, 2e-4], [3e-3, 1e-4], [8e-5, 3e-4], [1e-5, 9e-6]])


@exercise(1)
def ex1(terms_to_stay, families):
    """The first N from which every error stays below the tolerance: the lesson's study and a made-up one."""
    for name, tol in (("piecewise-legendre", 1e-3), ("free-free-eb", 1e-2), ("legendre", 1e-4)):
        want = families.terms_to_reach(name, tol)
        got = call(terms_to_stay, families, name, tol, name="terms_to_stay", allow_none=True)
        require(got == want, f"terms_to_stay(families, {name!r}, {tol}) = {got}, but the errors first stay "
                             f"below {tol} at N = {want}")
    for tol, want in ((1e-3, 9), (0.2, 3), (5e-3, 5), (1e-6, None)):
        got = call(terms_to_stay, _MADE_UP, "made-up", tol, name="terms_to_stay", allow_none=True)
        require(got == want, f"on a study the check made up (errors dip below {tol} and rise again), "
                             f"terms_to_stay gives {got}, expected {want}: the errors must *stay* below, "
                             "and None when they never do")
    return f"N = {terms_to_stay(families, 'piecewise-legendre', 1e-3)} for the piecewise family."


def _lowest(shaft):
    from ritzedu.analysis import modal
    from ritzedu.assembly import assemble
    from ritzedu.model import Rotor, Supports

    rotor = Rotor(shaft, supports=Supports("clamped", "free"), name="cantilever")
    return modal(assemble(rotor, "legendre", 8), speed=0.0).frequencies[0]


@exercise(2)
def ex2(cantilever_frequency):
    """The student's cantilever frequency for the lesson's shaft and for a stubby one, recomputed."""
    from ritzedu.model import Shaft

    for shaft in (Shaft(2738.0, 0.02499), Shaft(300.0, 0.08)):
        got = call(cantilever_frequency, shaft, name="cantilever_frequency")
        close(got, _lowest(shaft), f"cantilever_frequency(Shaft({shaft.kappa_prime}, {shaft.radius}))", rtol=1e-6)
    slender = cantilever_frequency(Shaft(2738.0, 0.02499))
    require(abs(slender / 1.8751041**2 - 1) < 0.01, f"the slender cantilever gives {slender}, not about 3.516")
    return (f"{slender:.4f} for the slender shaft, {cantilever_frequency(Shaft(300.0, 0.08)):.4f} for the stubby "
            "one: shear and rotary inertia lower it below the Euler-Bernoulli 3.516.")


@exercise(3)
def ex3(explorer, legendre_10):
    """The explorer shows Legendre alone for N = 4..10, and the stored row is the direct N = 10 solve."""
    from ritzedu.analysis import campbell
    from ritzedu.assembly import assemble

    values = explorer.values()
    require(tuple(values["bases"]) == ("legendre",), f"the explorer shows {tuple(values['bases'])}: "
                                                      "use explorer.set(bases=('legendre',), terms=(4, 10))")
    require(tuple(values["terms"]) == (4, 10), f"the explorer's N range is {tuple(values['terms'])}, not (4, 10)")
    direct = campbell(assemble(explorer.rotor, "legendre", 10), max_speed=50.0, count=26).critical_speeds()
    close(np.sort(np.asarray(legendre_10, dtype=float)), direct.speeds, "legendre_10 (against a direct N = 10 run)",
          rtol=1e-8)
    return "the explorer runs the same study as rz.convergence_study."

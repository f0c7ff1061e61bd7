from .common import *  # noqa: F401,F403
"""Hidden tests of lesson 12 (parameter studies): the student's first-order formulas on sensitivities of
the test's own rotors (``hidden_rotors()``), parameters and tolerances.

References: ex1 the first-order standard deviation sqrt(sum_p (dOmega/dp sigma_p)^2), computed here
from the same sensitivity (deterministic: rtol 1e-9); ex2 the parameter with the largest
|dOmega/dp| sigma_p, on cases chosen with a clear winner (the runner-up at most 80 % of it), so
that a ranking by moving each parameter in the full model gives the same answer.
"""

import numpy as np

_PATHS = ("bearings[0].kyy", "bearings[0].kzz", "bearings[1].kyy", "bearings[1].czz", "disks[0].mass_ratio",
          "shaft.kappa_prime")
_SENSITIVITIES = []


def _sensitivities():
    """dOmega_c/dp of the first two hidden rotors (free-free-eb, N = 10), made once per kernel."""
    if not _SENSITIVITIES:
        import ritzedu as rz

        for rotor in hidden_rotors()[:2]:
            _SENSITIVITIES.append(rz.critical_speed_sensitivity(rz.assemble(rotor, "free-free-eb", 10), list(_PATHS),
                                                                max_speed=45.0))
    return _SENSITIVITIES


def _tolerances(sens, fractions):
    """{path: fraction * |nominal value|}: a tolerance per parameter of ``sens``."""
    return {p: float(f * abs(v)) for p, v, f in zip(sens.parameters, sens.values, fractions)}


_FRACTIONS = ((0.025, 0.025, 0.025, 0.1, 0.02, 0.05), (0.08, 0.01, 0.03, 0.2, 0.004, 0.1),
              (0.01, 0.06, 0.01, 0.05, 0.01, 0.3))


def _first_order(sens, tolerances):
    s = np.array([tolerances[p] for p in sens.parameters])
    return np.sqrt(np.sum((np.asarray(sens.derivatives) * s[None, :]) ** 2, axis=1))


def ex1(linear_sigma):
    """linear_sigma on two hidden rotors' sensitivities, three tolerance sets each."""
    for r, sens in enumerate(_sensitivities()):
        for c, fractions in enumerate(_FRACTIONS):
            tolerances = _tolerances(sens, fractions)
            what = f"linear_sigma(rotor {r + 1}, tolerance set {c + 1})"
            agree(call(linear_sigma, sens, dict(tolerances), what=what), _first_order(sens, tolerances), what,
                  rtol=1e-9, atol=1e-14)


def _ranking_cases():
    """(sens, index, tolerances, winner) with the runner-up's effect at most 80 % of the winner's."""
    cases = []
    for sens in _sensitivities():
        for fractions in _FRACTIONS:
            tolerances = _tolerances(sens, fractions)
            s = np.array([tolerances[p] for p in sens.parameters])
            for index in range(len(sens.speeds)):
                effect = np.abs(np.asarray(sens.derivatives)[index]) * s
                order = np.argsort(effect)[::-1]
                if effect[order[1]] <= 0.8 * effect[order[0]]:
                    cases.append((sens, index, tolerances, sens.parameters[int(order[0])]))
    return cases


def ex2(most_influential):
    """most_influential on the hidden rotors: every critical speed and tolerance set with a clear winner."""
    cases = _ranking_cases()
    for number, (sens, index, tolerances, winner) in enumerate(cases):
        what = f"most_influential (test case {number + 1}, critical speed {index + 1})"
        got = call(most_influential, sens, index, dict(tolerances), what=what)
        check(type(got) is str, f"{what} should return a parameter path, a str")
        check(got == winner, f"{what} is not the parameter that moves that critical speed most")

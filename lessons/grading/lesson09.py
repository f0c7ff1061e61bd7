from .common import *  # noqa: F401,F403
# Hidden tests of lesson 09 (unbalance response): the student's functions on the test's inputs.
#
# References: exercise 1 compares with rz.unbalance_response (modal route, all modes: equal to the direct
# route to round-off) on other rotors, loads, speeds and stations; exercise 2 counts the smallest k from
# the definition, on another rotor with tolerances placed between the truncation errors of that rotor;
# exercise 3 builds its own explorer on another rotor and recomputes the peaks with rz.unbalance_response.

import numpy as np

_GRID = "0:50:6"
_CANDIDATES = (4, 8, 12, 16, 20)


def _case(which, terms, eccentricity=1e-3, position=None):
    import ritzedu as rz

    rotor = hidden_rotors()[which]
    system = rz.assemble(rotor, "free-free-eb", terms)
    disk = rotor.disks[0]
    unbalance = rz.Unbalance(disk.x if position is None else position, disk.mass_ratio, eccentricity)
    return system, unbalance


def ex1(disk_amplitude):
    import ritzedu as rz
    from ritzedu.response import unbalance_vector

    for which, position, speeds, stations in ((0, None, (3.1, 26.0), (0.71, 0.2)), (2, 0.45, (9.7,), (1.0, 0.6))):
        system, unbalance = _case(which, 8, eccentricity=2e-3, position=position)
        Q0 = unbalance_vector(system, [unbalance])
        for speed in speeds:
            response = rz.unbalance_response(system, [speed], unbalances=[unbalance], method="modal")
            for x in stations:
                got = number(call(disk_amplitude, system, Q0, speed, x, what="disk_amplitude"), "disk_amplitude")
                agree(got, response.magnitude(x, "v")[0],
                      f"disk_amplitude on a rotor of the test's at speed {speed:g}, x = {x:g}", rtol=1e-7)


def ex2(smallest_k):
    import ritzedu as rz

    system, unbalance = _case(0, 6)
    worst = {k: rz.unbalance_response(system, _GRID, unbalances=[unbalance], method="modal", modes=k)
             .truncation_error.max() for k in _CANDIDATES}
    errors = sorted(set(worst.values()), reverse=True)
    tolerances = (np.sqrt(errors[0] * errors[1]), 3.0 * errors[0], errors[-1] / 3.0)
    for tolerance in tolerances:
        want = next((k for k in _CANDIDATES if worst[k] < tolerance), None)
        got = call(smallest_k, system, unbalance, tolerance, what="smallest_k")
        what = f"smallest_k on a rotor of the test's (tolerance {tolerance:.3g})"
        check(want is not None or got is None, f"{what} is not right")
        check(want is None or (got is not None and integer(got, what) == want), f"{what} is not right")


def ex3(peaks_at):
    import ritzedu as rz

    system, unbalance = _case(1, 8)
    explorer = rz.widgets.UnbalanceExplorer(system, max_speed=50.0, count=101)
    for x in (0.3, 0.82):
        got = call(peaks_at, explorer, x, what="peaks_at")
        values = explorer.values()
        check(np.isclose(values["damping_scale"], 0.01) and np.isclose(values["at"], x),
              f"peaks_at(explorer, {x}) should leave the explorer at 1 % damping and the response at x = {x}")
        want = rz.unbalance_response(system, (0.0, 50.0), unbalances=[unbalance], damping_scale=0.01, at=x,
                                     coarse=101).peaks["v"]
        got = array(got, f"peaks_at(explorer, {x}) on a rotor of the test's")
        check(got.shape == (len(want),), f"peaks_at(explorer, {x}) on a rotor of the test's should give one "
                                         "speed per refined peak of |v|")
        agree(got, [p.speed for p in want], f"peaks_at(explorer, {x}) on a rotor of the test's", rtol=1e-8)

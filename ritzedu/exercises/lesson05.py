"""Checks of lesson 05 (critical speeds and the Campbell diagram, Fig. 3, Table 1)."""

import numpy as np

from . import call, close, exercise, lesson_rotor, require


def _with_bearings(**params):
    rotor = lesson_rotor()
    for i in range(len(rotor.bearings)):
        rotor = rotor.with_bearing(i, **params)
    return rotor


def _rest_pair(k):
    """The two lowest whirl frequencies at rest, from scipy's eigenvalues of (R, S) (not ritzedu's modal)."""
    import scipy.linalg

    from ritzedu.assembly import assemble

    S, R = assemble(_with_bearings(kyy=k, kzz=k), "free-free-eb", 10).state_matrices(0.0)
    lam = scipy.linalg.eigvals(R, S)
    return np.sort(lam.imag[lam.imag > 1e-9])[:2]


@exercise(1)
def ex1(rest_frequencies):
    """The first pair at rest with isotropic bearings k: equal, and equal to the check's own solve, two k."""
    for k in (407.4, 905.0):
        got = call(rest_frequencies, k, name="rest_frequencies")
        close(got, _rest_pair(k), f"rest_frequencies({k}) (the prompt fixes free-free-eb, N = 10, speed 0)",
              rtol=1e-8)
        got = np.asarray(got, dtype=float)
        require(abs(got[0] - got[1]) < 1e-6 * abs(got[0]), f"rest_frequencies({k}): should be an equal pair")
    return "an axisymmetric rotor has equal pairs at rest; k_yy != k_zz is what splits them in Fig. 3."


def _moved_sliders(explorer):
    """The explorer's sliders (other than k_yy) that are not at their starting values, by name."""
    try:
        values, initial = explorer.values(), dict(explorer.initial, terms=10, basis="free-free-eb")
        return [name for name, start in initial.items() if name != "kyy" and values.get(name) != start]
    except Exception:  # not an explorer: the hint below says what is off without it
        return []


@exercise(2)
def ex2(explorer, speeds_at):
    """speeds_at(kyy) at two values against rz.campbell for the rotor with that k_yy on both bearings."""
    from ritzedu.analysis import campbell
    from ritzedu.assembly import assemble

    try:
        start = float(explorer.values()["kyy"])
    except Exception:
        start = None
    try:
        for kyy in (600.0, 480.0):
            got = call(speeds_at, kyy, name="speeds_at")
            want = campbell(assemble(_with_bearings(kyy=kyy), "free-free-eb", 10), max_speed=50.0,
                            count=26).critical_speeds().speeds
            moved = _moved_sliders(explorer)
            where = f" (your explorer's sliders {', '.join(moved)} are not at their starting values: " \
                    "reset them with explorer.set(...))" if moved else ""
            close(got, want, f"speeds_at({kyy}){where}", rtol=1e-7)
    finally:
        if start is not None:
            explorer.set(**{"kyy": start})  # put back what the check moved
    return "the explorer's table is ritzedu.campbell's, for the changed rotor (k_yy put back)."


@exercise(3)
def ex3(to_rpm):
    """rpm = Omega / tau * 60 / (2 pi), at the lesson's first critical speed and at the check's numbers."""
    from ritzedu.analysis import campbell
    from ritzedu.assembly import assemble

    rotor = lesson_rotor()
    first = campbell(assemble(rotor, "free-free-eb", 10), max_speed=50.0, count=26).critical_speeds()
    cases = [(first.speeds[0], rotor.scales.tau, first.to_dict()[0]["speed_rpm"]),
             (3.0, 0.01, rotor.scales.rpm(3.0) * rotor.scales.tau / 0.01),
             (17.25, 0.0042, 17.25 / 0.0042 * 30 / np.pi)]
    for speed, tau, want in cases:
        close(call(to_rpm, speed, tau, name="to_rpm"), want, f"to_rpm({speed:.6g}, {tau})", rtol=1e-10)
    return f"the first critical speed is {float(to_rpm(first.speeds[0], rotor.scales.tau)):.0f} rpm."

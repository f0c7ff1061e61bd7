"""Checks of lesson 09 (unbalance response, Eqs. 34-38, Fig. 9): the student's functions, recomputed."""

import functools

import numpy as np

from . import call, close, exercise, lesson_rotor, require, second_rotor


@functools.lru_cache(maxsize=None)
def _case(which):
    from ritzedu.assembly import assemble
    from ritzedu.response import Unbalance, unbalance_vector

    rotor = lesson_rotor() if which == "lesson" else second_rotor()
    system = assemble(rotor, "free-free-eb", 10)
    unbalance = Unbalance.on_disk(rotor, 0, eccentricity=1e-3)
    return system, unbalance, unbalance_vector(system, [unbalance])


@exercise(1)
def ex1(disk_amplitude):
    """|v(x_d)| by the student's direct solve against the modal route, two rotors and two speeds each."""
    from ritzedu.analysis import campbell
    from ritzedu.response import unbalance_response

    for which in ("lesson", "second"):
        system, unbalance, Q0 = _case(which)
        second_critical = campbell(system, max_speed=50.0, count=51).critical_speeds().speeds[1]
        for speed in (second_critical, 17.3):
            want = unbalance_response(system, [speed], unbalances=[unbalance], method="modal").magnitude(unbalance.x, "v")[0]
            got = call(disk_amplitude, system, Q0, speed, unbalance.x, name="disk_amplitude")
            close(got, want, f"disk_amplitude on the {which} rotor at speed {speed:.4g}", rtol=1e-7)
    system, unbalance, Q0 = _case("lesson")
    peak = disk_amplitude(system, Q0, campbell(system, max_speed=50.0, count=51).critical_speeds().speeds[1], 1.0)
    return f"|v(1)| = {peak:.4g} L at critical speed 2, {peak / unbalance.eccentricity:.1f} times the eccentricity."


@functools.lru_cache(maxsize=None)
def _worst(k):
    from ritzedu.response import unbalance_response

    system, unbalance, _ = _case("lesson")
    return unbalance_response(system, "0:50:51", unbalances=[unbalance], method="modal", modes=k).truncation_error.max()


@exercise(2)
def ex2(smallest_k):
    """The fewest kept modes (10, 15, ..., 35) whose truncation error stays below a tolerance, two tolerances."""
    for tolerance in (1e-4, 1e-2):
        want = next(k for k in (10, 15, 20, 25, 30, 35) if _worst(k) < tolerance)
        got = call(smallest_k, tolerance, name="smallest_k")
        require(got == want, f"smallest_k({tolerance}) = {got}; with k = {want} the largest truncation error is "
                             f"{_worst(want):.2e}, with k = {want - 5} it is {_worst(want - 5):.2e}")
    return f"k = {smallest_k(1e-4)} of {_case('lesson')[0].n * 2} modes for 1e-4."


@exercise(3)
def ex3(explorer, peaks_025):
    """The explorer is at 1 % damping and x = 0.25, and the stored peaks are rz.unbalance_response's there."""
    from ritzedu.response import unbalance_response

    values = explorer.values()
    require(np.isclose(values["damping_scale"], 0.01) and np.isclose(values["at"], 0.25),
            f"the explorer is at damping scale {values['damping_scale']:.3g} and x = {values['at']:.3g}: "
            "use explorer.set(damping_scale=0.01, at=0.25)")
    system, unbalance, _ = _case("lesson")
    ref = unbalance_response(system, (0.0, explorer.max_speed), unbalances=[unbalance], damping_scale=0.01,
                             at=0.25, coarse=explorer.count)
    close(peaks_025, [p.speed for p in ref.peaks["v"]], "peaks_025 (against rz.unbalance_response at x = 0.25)",
          rtol=1e-8)
    return "the explorer shows rz.unbalance_response at the chosen x."

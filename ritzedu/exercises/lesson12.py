"""Checks of lesson 12 (parameter studies): the student's first-order formulas on sensitivities of the
check's own making, judged against the full model: finite differences of critical speeds continued by
``study`` (exercise 1) and each parameter moved by its tolerance, Newton from the nominal critical
speed (exercise 2), so that neither a constant nor the lesson's printed numbers can pass."""

import numpy as np

from . import Hint, call, close, exercise, require

# relative step of the central differences: the truncation error is O(h^2); at 1e-3 the differences
# are within 5e-6 of the left/right-eigenvector derivatives, at 5e-4 within 1.2e-6 (a quarter), so
# the comparison allows 1e-5
_STEP = 5e-4


def _system():
    from ritzedu.assembly import assemble

    from . import lesson_rotor

    return assemble(lesson_rotor(), "free-free-eb", 10)


def _central_differences(system, path, value, columns):
    """dOmega_c/dp of every critical speed by a central difference of the full model (continued speeds)."""
    from ritzedu.studies import study

    h = _STEP * abs(value)
    frame = study(system, {path: [value - h, value + h]}, design="grid", executor="serial", progress=False).frame
    return (frame[columns].to_numpy()[1] - frame[columns].to_numpy()[0]) / (2 * h)


@exercise(1)
def ex1(linear_sigma):
    """First-order standard deviations: one parameter against finite differences, two by root-sum-square."""
    from ritzedu.analysis.critical import find_critical_speeds
    from ritzedu.studies import critical_speed_sensitivity

    system = _system()
    found = find_critical_speeds(system, max_speed=50.0)
    paths = ["disks[0].mass_ratio", "bearings[1].kyy"]
    tolerances = {"disks[0].mass_ratio": 0.004, "bearings[1].kyy": 6.0}
    columns = [f"critical_speed_{i + 1}" for i in range(len(found.speeds))]
    singles = []
    for path in paths:
        sens = critical_speed_sensitivity(system, [path], critical_speeds=found)
        once = np.asarray(call(linear_sigma, sens, {path: tolerances[path]}, name="linear_sigma"), dtype=float)
        require(once.shape == found.speeds.shape, f"linear_sigma returned shape {once.shape}: one standard "
                f"deviation per critical speed of sens, shape {found.speeds.shape}")
        twice = call(linear_sigma, sens, {path: 2 * tolerances[path]}, name="linear_sigma")
        close(twice, 2 * once, f"linear_sigma with {path}'s tolerance doubled (to first order the standard "
              "deviation is proportional to the tolerance), against twice the original", rtol=1e-9)
        slope = _central_differences(system, path, float(sens.values[0]), columns)
        singles.append(np.abs(slope) * tolerances[path])
        got = call(linear_sigma, sens, {path: tolerances[path]}, name="linear_sigma")
        close(got, singles[-1], f"linear_sigma for the one parameter {path} (sigma {tolerances[path]}; compared "
              "with finite differences of the full model)", rtol=1e-5)
    both = critical_speed_sensitivity(system, paths, critical_speeds=found)
    got = call(linear_sigma, both, dict(tolerances), name="linear_sigma")
    close(got, np.hypot(*singles), "linear_sigma for both parameters together (independent parameters: "
          "their variances add)", rtol=1e-5)
    return "one sensitivity solve gives what two full-model solves per parameter give."


@exercise(2)
def ex2(most_influential):
    """The parameter moving each critical speed most, checked by moving each one in the full model."""
    from ritzedu.analysis.newton import newton_critical_speed
    from ritzedu.assembly import assemble
    from ritzedu.model.edit import with_parameter
    from ritzedu.studies import critical_speed_sensitivity

    from . import lesson_rotor

    system = _system()
    paths = ["bearings[0].kyy", "bearings[1].kyy", "bearings[1].kzz", "disks[0].mass_ratio"]
    tolerances = {"bearings[0].kyy": 30.0, "bearings[1].kyy": 10.0, "bearings[1].kzz": 40.0,
                  "disks[0].mass_ratio": 0.003}
    other = critical_speed_sensitivity(system, paths)
    n = system.n
    for index in (0, 3, 5):
        moved = {}
        for i, p in enumerate(paths):
            perturbed = assemble(with_parameter(lesson_rotor(), p, other.values[i] + tolerances[p]),
                                 "free-free-eb", 10)
            speed, _, _ = newton_critical_speed(perturbed, other.speeds[index], other.eigenvalues[index].real,
                                                other.vectors[:n, index])
            moved[p] = abs(speed - other.speeds[index])
        answer = call(most_influential, other, index, dict(tolerances), name="most_influential")
        require(type(answer) is str, f"most_influential should return a path (a str), not {type(answer).__name__}")
        require(answer in paths, f"most_influential({index}) = {answer!r} is not one of sens.parameters")
        if moved[answer] < max(moved.values()):
            raise Hint(f"for critical speed {index + 1} (index {index}), moving {answer} by its tolerance in the "
                       "full model is not the largest shift: weigh |dOmega/dp| by each parameter's own tolerance")
    return "the first-order ranking picks the parameter that moves each speed most"

"""Checks of lesson 12 (parameter studies): the student's first-order formulas on sensitivities of the
check's own making, judged against a Monte Carlo study and against the full model moved parameter by
parameter (Newton from the nominal critical speed), so neither a constant nor the lesson's printed
numbers can pass."""

import numpy as np

from . import Hint, call, close, exercise, require


def _system():
    from ritzedu.assembly import assemble

    from . import lesson_rotor

    return assemble(lesson_rotor(), "free-free-eb", 10)


@exercise(1)
def ex1(linear_sigma):
    """First-order standard deviations of every critical speed vs a 200-sample Monte Carlo study."""
    from ritzedu.studies import critical_speed_sensitivity, study

    system = _system()
    paths = ["disks[0].mass_ratio", "bearings[1].kyy"]
    tolerances = {"disks[0].mass_ratio": 0.004, "bearings[1].kyy": 6.0}
    other = critical_speed_sensitivity(system, paths)
    got = call(linear_sigma, other, tolerances, name="linear_sigma")
    mc = study(system, {p: f"normal({other.values[i]}, {tolerances[p]})" for i, p in enumerate(paths)},
               samples=200, seed=5, executor="serial", progress=False)
    spread = mc.frame[[f"critical_speed_{i + 1}" for i in range(len(other.speeds))]].std().to_numpy()
    close(got, spread, "linear_sigma(new sensitivity, new tolerances) against the Monte Carlo spread "
          "(hint: sum the squares of dOmega/dp * sigma_p)", rtol=0.15)
    return f"first order {np.round(got, 5)} against Monte Carlo {np.round(spread, 5)}"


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
        truth = max(moved, key=moved.get)
        answer = call(most_influential, other, index, tolerances, name="most_influential")
        require(isinstance(answer, str), f"most_influential should return a path (a string), not {answer!r}")
        if answer != truth:
            raise Hint(f"for critical speed {index + 1} the largest shift comes from {truth} (shifts "
                       + ", ".join(f"{p}: {v:.2e}" for p, v in moved.items()) + f"); yours: {answer!r}")
    return "the first-order ranking picks the parameter that moves each speed most"

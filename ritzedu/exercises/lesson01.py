"""Checks of lesson 01 (kinematics and energies, Eqs. 1-6): each reruns the student's function."""

import numpy as np

from . import Hint, call, close, exercise, lesson_rotor, second_rotor, require


def _system(rotor):
    from ritzedu.assembly import assemble

    return assemble(rotor, "legendre", 6)


@exercise(1)
def ex1(kinetic_energy_z):
    """T of a unit rigid translation in Z: 1/2 (1 + mu_d) by Eqs. (1)-(3), on two rotors."""
    for rotor in (lesson_rotor(), second_rotor()):
        T = call(kinetic_energy_z, _system(rotor), name="kinetic_energy_z")
        mu = sum(d.mass_ratio for d in rotor.disks)
        close(T, 0.5 * (1 + mu), f"T for a rotor with mu_d = {mu}", rtol=1e-9)
    return "on both rotors T = (1 + mu_d)/2: the shaft's unit mass plus the disk's."


@exercise(2)
def ex2(shear_energy):
    """V of v = x, alpha = 0: kappa'/2 by Eq. (4), on two shafts."""
    for rotor in (lesson_rotor(), second_rotor()):
        V = call(shear_energy, _system(rotor), name="shear_energy")
        close(V, 0.5 * rotor.shaft.kappa_prime, f"V for kappa' = {rotor.shaft.kappa_prime}", rtol=1e-9)
    return "V = kappa'/2 for any shaft: the shear parameter is the price of v' - alpha = 1."


@exercise(3)
def ex3(bearing_force):
    """Eq. (6) by hand, F = -K (v, w), on the prompt's bearing and on one the check picks."""
    from ritzedu.model import Bearing

    cases = (({"kyy": 400.0, "kzz": 600.0, "kyz": 50.0, "kzy": -50.0}, 0.01),
             ({"kyy": 310.0, "kzz": 720.0, "kyz": -35.0, "kzy": 80.0}, -0.023))
    for params, w in cases:
        bearing = Bearing(0.0, "linear", params)
        F = call(bearing_force, bearing, w, name="bearing_force")
        want = -np.array([params["kyz"] * w, params["kzz"] * w])
        require(np.shape(F) == (2,), f"bearing_force should return (F_y, F_z), got shape {np.shape(F)}")
        close(F, want, f"F for {params} and w = {w}", rtol=1e-10)
    return "F_y = -k_yz w: the cross-coupling pushes sideways."

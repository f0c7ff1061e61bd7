from .common import *  # noqa: F401,F403
"""Hidden tests of lesson 01 (kinematics and energies, Eqs. 1-6): the student's functions on other rotors.

References: Eqs. (1)-(3) by hand (T of a unit rigid translation is (1 + sum mu_d)/2), Eq. (4) by hand
(V of v = x, alpha = 0 is kappa'/2) and Eq. (6) (F = -K (v, w)).
"""

import numpy as np


def _systems():
    """Hidden rotors, one with a shaft of another kappa', each in two bases that contain 1 and x."""
    from ritzedu.assembly import assemble
    from ritzedu.model.edit import with_parameter

    rotors = hidden_rotors()
    rotors.append(with_parameter(rotors[1], "shaft.kappa_prime", 950.0))
    return [assemble(rotor, basis, n) for rotor, (basis, n) in
            zip(rotors, (("legendre", 7), ("free-free-eb", 8), ("legendre", 5), ("free-free-eb", 6)))]


def ex1(kinetic_energy_z):
    for system in _systems():
        mu = sum(float(d.mass_ratio) for d in system.rotor.disks)
        T = number(call(kinetic_energy_z, system, what="kinetic_energy_z(system)"), "kinetic_energy_z(system)")
        agree(T, 0.5 * (1.0 + mu), f"kinetic_energy_z on a rotor with mu_d = {mu} ({system.label})", rtol=1e-9)


def ex2(shear_energy):
    for system in _systems():
        kappa = float(system.rotor.shaft.kappa_prime)
        V = number(call(shear_energy, system, what="shear_energy(system)"), "shear_energy(system)")
        agree(V, 0.5 * kappa, f"shear_energy on a shaft with kappa' = {kappa} ({system.label})", rtol=1e-9)


def ex3(bearing_force):
    from ritzedu.model import Bearing

    rng = np.random.default_rng(6)
    for w in (0.017, -0.0041, 0.3, 1e-5):
        k = rng.uniform(-200.0, 900.0, 4)
        params = {"kyy": abs(k[0]), "kzz": abs(k[1]), "kyz": k[2], "kzy": k[3]}
        bearing = Bearing(0.0, "linear", params)
        F = array(call(bearing_force, bearing, w, what="bearing_force(bearing, w)"),
                  "bearing_force(bearing, w)", shape=(2,))
        agree(F, [-params["kyz"] * w, -params["kzz"] * w], f"bearing_force for a bearing of the test's, w = {w}",
              rtol=1e-10, atol=1e-14)

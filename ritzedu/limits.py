"""The documented range of every number a model or an analysis accepts (all dimensionless).

Values beyond these limits are refused with an error naming the field and the limit. They are
far beyond any physical rotor, and well inside the range where the double-precision matrices
and their eigen-solution stay trustworthy; a value past them would overflow the matrices
(``external_damping = 1e308``) or drown every other term in round-off (a bearing of 1e18
against a shaft stiffness of order 1e3). Scalings as in docs/theory/scaling.md.

For a rigid support, use an end condition (``pinned``, ``clamped``) instead of a huge bearing;
for a very heavy disk, model the disk as the structure and the shaft as the attachment.
"""

__all__ = ["MAX_SPEED", "MAX_KAPPA_PRIME", "MAX_RADIUS", "MAX_EXTERNAL_DAMPING", "MAX_INTERNAL_DAMPING",
           "MAX_MASS_RATIO", "MAX_GYRATION", "MAX_COEFFICIENT", "SCALE_RANGE", "MAX_NAME_LENGTH", "MAX_STATIONS", "ECCENTRICITY_RANGE"]

#: largest spin speed Omega (units of 1/tau) of any analysis; the lee2002 critical speeds lie below 50
MAX_SPEED = 1e6
#: largest shear stiffness kappa' = kappa G A L^2/(E I) (Eq. 5); a slender steel shaft has ~1e3 to 1e6.
#: From 1e7 the assembly takes the shaft's shear-rigid form (ritzedu.assembly.shear_rigid), where the
#: value no longer enters the matrices
MAX_KAPPA_PRIME = 1e12
#: largest shaft radius r = 2 sqrt(I/A)/L: beyond 1 the "shaft" is shorter than it is thick
MAX_RADIUS = 1.0
#: largest external (viscous) shaft damping c_e = c_E tau/(rho A); the first mode is critically damped near 10
MAX_EXTERNAL_DAMPING = 1e6
#: largest Kelvin-Voigt retardation time eta = t_r/tau (real materials: 1e-6 to 1e-2)
MAX_INTERNAL_DAMPING = 10.0
#: largest disk mass ratio mu = m/(rho A L)
MAX_MASS_RATIO = 1e6
#: largest disk radius of gyration (polar or transverse) scaled by L
MAX_GYRATION = 10.0
#: largest magnitude of any number a bearing model takes (stiffness k L^3/EI, damping c L^3/(tau EI),
#: speeds and the rest); lee2002's bearings are about 400 to 650. Below this limit the matrices stay
#: finite; whether their eigen-solution can be trusted (a stiff bearing with a global basis loses the
#: shaft's terms in round-off) is checked by the analysis, which names the remedy
MAX_COEFFICIENT = 1e20
#: (smallest, largest) dimensional scale tau [s], length [m], flexural rigidity [N m^2]
SCALE_RANGE = (1e-100, 1e100)
#: longest name of a rotor, disk or bearing (characters)
MAX_NAME_LENGTH = 200
#: most disks and bearings of one rotor (together): each splits the quadrature, and the work of every
#: eigen-solution's mode classification grows with the number of segments (1000 disks: about 40 s for
#: ``ritzedu critical``; lee2002 has 3)
MAX_STATIONS = 1000
#: (smallest nonzero, largest) unbalance eccentricity e/L: the response is linear in it, so beyond
#: these it only overflows (1e308: null magnitudes) or underflows (5e-324: zeros); real rotors have
#: 1e-7 to 1e-3
ECCENTRICITY_RANGE = (1e-100, 1.0)

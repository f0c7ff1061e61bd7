"""A reference finite-element model of the rotor (Timoshenko elements, Nelson & McVaugh 1976).

It exists to compare with the Ritz series: the same :class:`~ritzedu.model.Rotor`
gives a :class:`FEMSystem` (a :class:`~ritzedu.assembly.RitzSystem`) on which
every analysis of ritzedu runs, and :func:`fem_convergence` gives critical speeds
against the number of elements / degrees of freedom.

    import ritzedu as rz
    from ritzedu.fem import assemble_fem
    system = assemble_fem(rz.load("lee2002"), elements=40)
    rz.campbell(system).critical_speeds()
"""

from .element import element_matrices, shape_functions, shear_parameter
from .mesh import Mesh, build_mesh
from .system import DEFAULT_ELEMENTS, FEMSystem, assemble_fem

__all__ = ["assemble_fem", "FEMSystem", "Mesh", "build_mesh", "element_matrices", "shape_functions",
           "shear_parameter", "DEFAULT_ELEMENTS"]

"""The plugin's own tests: ritzedu's shipped contract suite, run on the Chebyshev family."""

from ritzedu.testing import BasisFamilyContract
from ritzedu_chebyshev import Chebyshev


class TestChebyshevContract(BasisFamilyContract):
    family = Chebyshev
    terms = 8

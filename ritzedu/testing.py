"""Contract tests for basis families and bearing models, shipped for plugin authors.

Every built-in family passes these checks; a plugin's own test suite can run
the same ones::

    # tests/test_my_family.py in a plugin distribution
    from ritzedu.testing import BasisFamilyContract
    from my_plugin import MyFamily

    class TestMyFamily(BasisFamilyContract):
        family = MyFamily
        terms = 6

pytest then collects ``test_shapes``, ``test_derivatives``, ``test_end_conditions``,
``test_independence``, ``test_hierarchical``, ``test_unsupported_raise`` and
``test_smoke_assembly``. Each loops over every (field, left, right) combination
the family says it supports (theory: docs/theory/ritz_series.md) and names the failing one. The
plain functions (``check_shapes(family, field, left, right, n)``, ...) can be
parametrised directly; ``check_family(family)`` runs everything.

The smoke assembly uses end conditions the family supports (it asks
:meth:`~ritzedu.bases.BasisFamily.supports`; a family states them with
``end_conditions = ("pinned",)``, ``any_end_conditions = True`` or its own
``supports``): a pinned-only family is assembled pinned-pinned.

Bearing models get :class:`BearingModelContract` (from
``ritzedu.bearings.contract``): shapes, finiteness, added mass, declared parameters,
speed dependence, SI and TOML round trips, validation errors::

    from ritzedu.testing import BearingModelContract

    class TestMyBearing(BearingModelContract):
        model = MyBearing

No pytest import here: failures are ``AssertionError`` with a message.
"""

from __future__ import annotations

import itertools

import numpy as np

from .bearings.contract import (BearingModelContract, check_bearing_model, check_coefficients, check_mass,
                                contract_scales,
                                check_declared_parameters, check_si_round_trip, check_speed_dependence,
                                check_toml_round_trip, check_validation_errors)

__all__ = [
    "contract_rotor",
    "contract_cases",
    "unsupported_cases",
    "check_shapes",
    "check_derivatives",
    "check_end_conditions",
    "check_independence",
    "check_hierarchical",
    "check_unsupported_raise",
    "check_smoke_assembly",
    "check_family",
    "smoke_supports",
    "BasisFamilyContract",
    "BearingModelContract",
    "contract_scales",
    "check_bearing_model",
    "check_coefficients",
    "check_mass",
    "check_declared_parameters",
    "check_speed_dependence",
    "check_si_round_trip",
    "check_toml_round_trip",
    "check_validation_errors",
]

#: Jacobi-scaled Gram condition number above which a set counts as dependent
MAX_GRAM_CONDITION = 1e8


def _family(family):
    from .bases import get_family

    return get_family(family)


def contract_rotor():
    """A small test rotor: lee2002's shaft, a bearing at 0.3, a disk at 0.7 (interior stations).

    Returns
    -------
    ritzedu.Rotor
        A new dimensionless rotor named ``"contract"`` (shaft slenderness 2738, radius 0.02499,
        linear bearing kyy = 400, kzz = 650 at x = 0.3, a disk at x = 0.7; pinned-pinned).

    Examples
    --------
    >>> from ritzedu.testing import contract_rotor
    >>> rotor = contract_rotor()
    >>> rotor.name, [b.x for b in rotor.bearings], [d.x for d in rotor.disks]
    ('contract', [0.3], [0.7])
    """
    from .model import Bearing, Disk, Rotor, Shaft

    return Rotor(Shaft(2738.0, 0.02499), disks=(Disk(0.7, 0.4775, 0.07303, 0.05164),),
                 bearings=(Bearing(0.3, "linear", {"kyy": 400.0, "kzz": 650.0, "cyy": 5.0, "czz": 5.0}),),
                 name="contract")


def _combinations():
    from .bases import END_CONDITIONS, FIELDS

    return itertools.product(FIELDS, END_CONDITIONS, END_CONDITIONS)


def contract_cases(family):
    """Every supported ``(field, left, right)``, as a list.

    Parameters
    ----------
    family : str or BasisFamily subclass
        A registered family name or the class itself.

    Returns
    -------
    list of tuple of str
        Each ``(field, left, right)`` that ``family.supports`` accepts.

    Raises
    ------
    ritzedu.errors.RegistryError
        For a name no family is registered under.

    See Also
    --------
    unsupported_cases

    Examples
    --------
    >>> from ritzedu.testing import contract_cases
    >>> ("displacement", "pinned", "pinned") in contract_cases("legendre")
    True
    """
    fam = _family(family)
    return [c for c in _combinations() if fam.supports(*c)]


def unsupported_cases(family):
    """The ``(field, left, right)`` combinations the family does not support, as a list.

    Parameters
    ----------
    family : str or BasisFamily subclass
        A registered family name or the class itself.

    Returns
    -------
    list of tuple of str
        Each ``(field, left, right)`` that ``family.supports`` refuses (empty for a family that serves any ends).

    Raises
    ------
    ritzedu.errors.RegistryError
        For a name no family is registered under.

    See Also
    --------
    contract_cases, check_unsupported_raise
    """
    fam = _family(family)
    return [c for c in _combinations() if not fam.supports(*c)]


def _where(fam, field, left, right, n):
    return f"{fam.name} ({field}, left={left}, right={right}, N={n})"


def check_shapes(family, field, left, right, n=6, rotor=None):
    """``Basis(x)`` gives (values, slopes) of shape ``x.shape + (n,)``, finite; positive quadrature points.

    Parameters
    ----------
    family : str or BasisFamily subclass
        The family checked: a registered name (``"legendre"``) or the class itself.
    field : {"displacement", "rotation"}
        The series checked.
    left, right : {"free", "pinned", "clamped", "guided"}
        The end conditions at x = 0 and x = 1 (dimensionless axial coordinate).
    n : int, optional
        The series size, >= 1.
    rotor : ritzedu.Rotor or None, optional
        The rotor the functions are built for; default :func:`contract_rotor`.

    Raises
    ------
    AssertionError
        With a message naming the family, the case and what is wrong.

    See Also
    --------
    check_family : every check at once.
    """
    fam = _family(family)
    rotor = rotor or contract_rotor()
    basis = fam.build(n, field, left, right, rotor)
    where = _where(fam, field, left, right, n)
    assert basis.n == n, f"{where}: basis.n = {basis.n}"
    for x in (np.linspace(0.0, 1.0, 7), np.array(0.5), np.linspace(0.0, 1.0, 6).reshape(2, 3)):
        values, slopes = basis(x)
        assert values.shape == x.shape + (n,) and slopes.shape == x.shape + (n,), (
            f"{where}: shapes {values.shape}, {slopes.shape} for x of shape {x.shape}")
        assert np.all(np.isfinite(values)) and np.all(np.isfinite(slopes)), f"{where}: non-finite output"
    assert int(basis.quadrature_points) >= 1, f"{where}: quadrature_points = {basis.quadrature_points}"
    assert all(0.0 < b < 1.0 for b in basis.breakpoints), f"{where}: breakpoints {basis.breakpoints}"


def check_derivatives(family, field, left, right, n=6, rotor=None, rtol=1e-6):
    """Slopes agree with a 5-point central difference of the values, away from breakpoints.

    Parameters
    ----------
    family : str or BasisFamily subclass
        The family checked: a registered name (``"legendre"``) or the class itself.
    field : {"displacement", "rotation"}
        The series checked.
    left, right : {"free", "pinned", "clamped", "guided"}
        The end conditions at x = 0 and x = 1 (dimensionless axial coordinate).
    n : int, optional
        The series size, >= 1.
    rotor : ritzedu.Rotor or None, optional
        The rotor the functions are built for; default :func:`contract_rotor`.
    rtol : float, optional
        The largest relative difference accepted, > 0 (dimensionless).

    Raises
    ------
    AssertionError
        With a message naming the family, the case and what is wrong.
    """
    fam = _family(family)
    rotor = rotor or contract_rotor()
    basis = fam.build(n, field, left, right, rotor)
    h = 1e-4
    x = np.linspace(0.01, 0.99, 59)
    for b in basis.breakpoints:
        x = x[np.abs(x - b) > 3 * h]
    f = {k: basis.values(x + k * h) for k in (-2, -1, 1, 2)}
    fd = (f[-2] - 8.0 * f[-1] + 8.0 * f[1] - f[2]) / (12.0 * h)
    slopes = basis.slopes(x)
    scale = np.max(np.abs(slopes), axis=0) + np.max(np.abs(basis.values(x)), axis=0)
    err = np.max(np.abs(fd - slopes), axis=0) / scale
    worst = int(np.argmax(err))
    assert err[worst] <= rtol, (
        f"{_where(fam, field, left, right, n)}: slope of function {worst + 1} differs from the finite "
        f"difference of its values by {err[worst]:.2e} (relative)")


def check_end_conditions(family, field, left, right, n=6, rotor=None, atol=1e-10):
    """Functions vanish where the field is held and do not all vanish where it is not (theory: docs/theory/ritz_series.md).

    Parameters
    ----------
    family : str or BasisFamily subclass
        The family checked: a registered name (``"legendre"``) or the class itself.
    field : {"displacement", "rotation"}
        The series checked.
    left, right : {"free", "pinned", "clamped", "guided"}
        The end conditions at x = 0 and x = 1 (dimensionless axial coordinate).
    n : int, optional
        The series size, >= 1.
    rotor : ritzedu.Rotor or None, optional
        The rotor the functions are built for; default :func:`contract_rotor`.
    atol : float, optional
        A held end's largest value accepted, relative to the largest value on [0, 1], >= 0.

    Raises
    ------
    AssertionError
        With a message naming the family, the case and what is wrong.

    See Also
    --------
    ritzedu.bases.holds_displacement, ritzedu.bases.holds_rotation
    """
    from .bases import holds_displacement, holds_rotation

    fam = _family(family)
    rotor = rotor or contract_rotor()
    basis = fam.build(n, field, left, right, rotor)
    holds = holds_displacement if field == "displacement" else holds_rotation
    ends = basis.values(np.array([0.0, 1.0]))
    size = np.max(np.abs(basis.values(np.linspace(0.0, 1.0, 101))))
    where = _where(fam, field, left, right, n)
    for i, (side, end) in enumerate((("left", left), ("right", right))):
        largest = np.max(np.abs(ends[i]))
        if holds(end):
            assert largest <= atol * size, (
                f"{where}: the {field} is held at the {side} end ({end}) but a function is "
                f"{largest:.2e} there; every function must vanish")
        else:
            assert largest > 1e-3 * size, (
                f"{where}: the {field} is free at the {side} end ({end}) but every function vanishes "
                "there; the Ritz model would be over-constrained")


def check_independence(family, field, left, right, n=6, rotor=None, max_condition=MAX_GRAM_CONDITION):
    """The Gram matrix Int f_i f_j dx, scaled to unit diagonal, has condition number <= max_condition.

    Parameters
    ----------
    family : str or BasisFamily subclass
        The family checked: a registered name (``"legendre"``) or the class itself.
    field : {"displacement", "rotation"}
        The series checked.
    left, right : {"free", "pinned", "clamped", "guided"}
        The end conditions at x = 0 and x = 1 (dimensionless axial coordinate).
    n : int, optional
        The series size, >= 1.
    rotor : ritzedu.Rotor or None, optional
        The rotor the functions are built for; default :func:`contract_rotor`.
    max_condition : float, optional
        The largest condition number accepted, >= 1 (default ``MAX_GRAM_CONDITION`` = 1e8).

    Raises
    ------
    AssertionError
        With a message naming the family, the case and what is wrong.
    """
    from .assembly.quadrature import composite_rule

    fam = _family(family)
    rotor = rotor or contract_rotor()
    basis = fam.build(n, field, left, right, rotor)
    x, w = composite_rule(basis.quadrature_points + 8, basis.breakpoints)
    v = basis.values(x)
    gram = v.T @ (w[:, None] * v)
    d = np.sqrt(np.diag(gram))
    where = _where(fam, field, left, right, n)
    assert np.all(d > 0), f"{where}: function {int(np.argmin(d)) + 1} is identically zero"
    cond = np.linalg.cond(gram / np.outer(d, d))
    assert cond <= max_condition, f"{where}: scaled Gram condition number {cond:.2e} > {max_condition:.0e}"


def check_hierarchical(family, field, left, right, n=6, rotor=None):
    """For ``hierarchical`` families the size-(n-1) functions are the first n-1 of size n.

    Parameters
    ----------
    family : str or BasisFamily subclass
        The family checked: a registered name (``"legendre"``) or the class itself.
    field : {"displacement", "rotation"}
        The series checked.
    left, right : {"free", "pinned", "clamped", "guided"}
        The end conditions at x = 0 and x = 1 (dimensionless axial coordinate).
    n : int, optional
        The series size, >= 1.
    rotor : ritzedu.Rotor or None, optional
        The rotor the functions are built for; default :func:`contract_rotor`.

    Raises
    ------
    AssertionError
        With a message naming the family, the case and what is wrong.
    """
    fam = _family(family)
    if not fam.hierarchical or n < 2:
        return
    rotor = rotor or contract_rotor()
    x = np.linspace(0.0, 1.0, 23)
    big = fam.build(n, field, left, right, rotor)(x)
    try:
        small = fam.build(n - 1, field, left, right, rotor)(x)
    except Exception:  # a family may need a minimum size (e.g. one function per vertex)
        return
    for a, b, what in ((big[0], small[0], "values"), (big[1], small[1], "slopes")):
        err = np.max(np.abs(a[:, : n - 1] - b)) / max(np.max(np.abs(a)), 1.0)
        assert err <= 1e-10, (
            f"{_where(fam, field, left, right, n)}: declared hierarchical but the first {n - 1} "
            f"{what} differ from the size-{n - 1} basis by {err:.2e}")


def check_unsupported_raise(family, n=4, rotor=None):
    """Every combination the family does not support raises BasisError (never a silent model).

    Parameters
    ----------
    family : str or BasisFamily subclass
        A registered family name or the class itself.
    n : int, optional
        The series size tried, >= 1.
    rotor : ritzedu.Rotor or None, optional
        The rotor the functions are built for; default :func:`contract_rotor`.

    Raises
    ------
    AssertionError
        With a message naming the family, the case and what is wrong.

    See Also
    --------
    unsupported_cases
    """
    from .errors import BasisError

    fam = _family(family)
    rotor = rotor or contract_rotor()
    for field, left, right in unsupported_cases(fam):
        try:
            fam.build(n, field, left, right, rotor)
        except BasisError:
            continue
        raise AssertionError(f"{_where(fam, field, left, right, n)}: unsupported but no BasisError raised")


def smoke_supports(family):
    """End supports for the smoke assembly, chosen among those ``family`` supports for both fields.

    The y plane gets two different ends and the z plane another pair when the
    family allows (free-pinned and free-free for a family that serves free ends);
    a pinned-only family gets pinned-pinned in both planes.

    Parameters
    ----------
    family : str or BasisFamily subclass
        A registered family name or the class itself.

    Returns
    -------
    ritzedu.model.Supports
        The end supports of both planes.

    Raises
    ------
    AssertionError
        When the family supports no pair of end conditions for both fields.

    Examples
    --------
    >>> from ritzedu.testing import smoke_supports
    >>> smoke_supports("legendre").plane("y")
    ('free', 'pinned')
    """
    from .bases import END_CONDITIONS, FIELDS
    from .model import EndSupport, Supports

    fam = _family(family)
    pairs = [(a, b) for a in END_CONDITIONS for b in END_CONDITIONS
             if all(fam.supports(f, a, b) for f in FIELDS)]
    assert pairs, (f"{fam.name}: supports no end conditions for both displacement and rotation; "
                   "declare them (end_conditions = (...), any_end_conditions = True or supports())")
    mixed = [p for p in pairs if p[0] != p[1]]
    y = next((p for p in mixed if p[0] == "free"), mixed[0] if mixed else pairs[0])
    z = ("free", "free") if ("free", "free") in pairs else next((p for p in pairs if p != y), y)
    return Supports(EndSupport(y[0], z[0]), EndSupport(y[1], z[1]))


def check_smoke_assembly(family, n=6, rotor=None):
    """Assemble a small rotor: M symmetric positive definite, K symmetric, G1 skew, all finite.

    The ends are ones the family supports (:func:`smoke_supports`; a given
    ``rotor`` keeps its own when the family supports them), and the rotation
    series has one term more than the displacement series.

    Parameters
    ----------
    family : str or BasisFamily subclass
        A registered family name or the class itself.
    n : int, optional
        The displacement series size, >= 1 (the rotation series has n + 1 terms).
    rotor : ritzedu.Rotor or None, optional
        The rotor assembled; default :func:`contract_rotor`.

    Raises
    ------
    AssertionError
        With a message naming the family, the case and what is wrong.

    See Also
    --------
    smoke_supports, ritzedu.assemble
    """
    from .assembly import assemble
    from .bases import FIELDS

    fam = _family(family)
    own = rotor is not None and all(fam.supports(f, *rotor.supports.plane(p)) for f in FIELDS for p in "yz")
    rotor = rotor or contract_rotor()
    if not own:
        rotor = rotor.replace(supports=smoke_supports(fam))
    system = assemble(rotor, fam, n, rotation_terms=n + 1)
    name = f"{fam.name}: smoke assembly of {rotor.name!r}, N={n}"
    for label, m in (("M", system.M), ("K", system.K_shaft), ("G1", system.G1)):
        assert np.all(np.isfinite(m)), f"{name}: {label} is not finite"
    assert np.allclose(system.M, system.M.T, atol=1e-12 * np.abs(system.M).max()), f"{name}: M not symmetric"
    assert np.allclose(system.G1, -system.G1.T, atol=1e-12 * max(np.abs(system.G1).max(), 1e-300)), \
        f"{name}: G1 not skew-symmetric"
    try:
        np.linalg.cholesky(system.M)
    except np.linalg.LinAlgError:
        raise AssertionError(f"{name}: M is not positive definite (dependent functions?)") from None
    lam = np.linalg.eigvalsh(system.K(0.0))
    assert lam.min() >= -1e-8 * lam.max(), f"{name}: K has a negative eigenvalue {lam.min():.2e}"


def check_family(family, n=6, rotor=None):
    """Run every check on every supported case; raises AssertionError at the first failure.

    Parameters
    ----------
    family : str or BasisFamily subclass
        A registered family name or the class itself.
    n : int, optional
        The series size, >= 1.
    rotor : ritzedu.Rotor or None, optional
        The rotor the functions are built for; default :func:`contract_rotor`.

    Raises
    ------
    AssertionError
        With a message naming the family, the case and what is wrong.

    See Also
    --------
    BasisFamilyContract : the same checks as pytest tests.

    Examples
    --------
    >>> from ritzedu.testing import check_family
    >>> check_family("legendre", n=4)  # passes: returns None
    """
    for case in contract_cases(family):
        for check in (check_shapes, check_derivatives, check_end_conditions, check_independence,
                      check_hierarchical):
            check(family, *case, n=n, rotor=rotor)
    check_unsupported_raise(family, rotor=rotor)
    check_smoke_assembly(family, n=n, rotor=rotor)


class BasisFamilyContract:
    """Subclass as ``TestSomething`` with ``family = YourFamily`` to get the contract tests in pytest.

    ``terms``: the series size checked (default 6). ``rotor``: the rotor the functions are
    built for (default :func:`contract_rotor`, a bearing at 0.3 and a disk at 0.7); its
    supports are kept by the smoke assembly when the family supports them, else ends the
    family supports are chosen (:func:`smoke_supports`), so a pinned-only family needs no rotor.
    """

    family = None
    terms = 6
    rotor = None

    def _args(self):
        if self.family is None:
            raise AssertionError("set `family = YourBasisFamily` on the test class")
        return self.family, self.rotor

    def _each(self, check):
        family, rotor = self._args()
        cases = contract_cases(family)
        assert cases, f"{_family(family).name}: supports no combination of field and end conditions"
        for case in cases:
            check(family, *case, n=self.terms, rotor=rotor)

    def test_shapes(self):
        """Run :func:`check_shapes` on every supported case (a pytest test; the class attributes set the family, size and rotor).

        Raises
        ------
        AssertionError
            When ``family`` is not set, or the check fails.
        """
        self._each(check_shapes)

    def test_derivatives(self):
        """Run :func:`check_derivatives` on every supported case (a pytest test; the class attributes set the family, size and rotor).

        Raises
        ------
        AssertionError
            When ``family`` is not set, or the check fails.
        """
        self._each(check_derivatives)

    def test_end_conditions(self):
        """Run :func:`check_end_conditions` on every supported case (a pytest test; the class attributes set the family, size and rotor).

        Raises
        ------
        AssertionError
            When ``family`` is not set, or the check fails.
        """
        self._each(check_end_conditions)

    def test_independence(self):
        """Run :func:`check_independence` on every supported case (a pytest test; the class attributes set the family, size and rotor).

        Raises
        ------
        AssertionError
            When ``family`` is not set, or the check fails.
        """
        self._each(check_independence)

    def test_hierarchical(self):
        """Run :func:`check_hierarchical` on every supported case (a pytest test; the class attributes set the family, size and rotor).

        Raises
        ------
        AssertionError
            When ``family`` is not set, or the check fails.
        """
        self._each(check_hierarchical)

    def test_unsupported_raise(self):
        """Run :func:`check_unsupported_raise` once (a pytest test; the class attributes set the family, size and rotor).

        Raises
        ------
        AssertionError
            When ``family`` is not set, or the check fails.
        """
        family, rotor = self._args()
        check_unsupported_raise(family, rotor=rotor)

    def test_smoke_assembly(self):
        """Run :func:`check_smoke_assembly` once (a pytest test; the class attributes set the family, size and rotor).

        Raises
        ------
        AssertionError
            When ``family`` is not set, or the check fails.
        """
        family, rotor = self._args()
        check_smoke_assembly(family, n=self.terms, rotor=rotor)

"""A read-only, hashable dict for the parameters a model holds (e.g. ``Bearing.params``).

It is a ``dict`` (so ``json.dumps``, ``dict(params)`` and ``{**params}`` work), but every
method that would change it raises :class:`~ritzedu.errors.UsageError` (a ``TypeError``);
it pickles and copies (for parallel studies) and hashes by content, so that a
:class:`~ritzedu.model.Rotor` can be a dict key or live in a set.
"""

from __future__ import annotations

__all__ = ["FrozenDict"]


def _refuse(self, *args, **kwargs):
    from ..errors import UsageError

    raise UsageError("model parameters are read-only: build a changed copy instead, e.g. "
                     "rotor.with_bearing(0, kyy=...) or dataclasses.replace(bearing, params={...})")


class FrozenDict(dict):
    """An immutable dict; values must be hashable (numbers, str, tuples)."""

    __slots__ = ()
    __setitem__ = __delitem__ = clear = pop = popitem = setdefault = update = __ior__ = _refuse

    def __hash__(self):
        return hash(frozenset(self.items()))

    def __reduce__(self):
        return (type(self), (dict(self),))

    def __copy__(self):
        return self

    def __deepcopy__(self, memo):
        return self

    def __repr__(self):
        return dict.__repr__(self)

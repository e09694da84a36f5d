"""The one base of handopt's own errors.

Every error that means "this input cannot be used" (a bad hand file, study config, manifold
artifact, design, parameter value) is a :class:`HandoptError`; its message names the parameter
or field and what is allowed.  Messages name Python parameters (``tips``, ``actuation``,
``storage``); the command line maps them to its flags (:data:`handopt.cli.FLAGS`).  They also
subclass :class:`ValueError`, as they did before the common base.  Anything else escaping
handopt is a bug and keeps its traceback.

An error about a quantity (a length, an angle) carries it: ``error.quantity`` is a
:class:`handopt.units.Quantity` (field, value in SI, unit, allowed range), and the message is its
description in SI after ``error.prefix`` (e.g. the file it came from).  Whoever maps the field to
an input of its own (a flag, a dataset column) shows the same quantity in that input's unit with
:meth:`HandoptError.describe` -- the convention of :mod:`handopt.units`.
"""
from __future__ import annotations

import re

# a message that concerns one parameter starts with its name: ``tips: ...``, ``hand_length ...``
_LEADING_FIELD = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)(?=[: ])")


class HandoptError(ValueError):
    """Bad input to handopt: the message names the parameter or field and what is allowed.

    The one base of handopt's own input errors (module docstring); a :class:`ValueError` too.

    Parameters
    ----------
    *args
        The message (and any further arguments, as for :class:`ValueError`).  Without them and with a
        ``quantity``, the message is ``prefix`` followed by the quantity's description in SI.
    quantity : handopt.units.Quantity, optional
        The quantity the error concerns (field, value in SI, unit, allowed range).
    prefix : str, default ""
        What comes before the quantity's description in the message, e.g. the file it came from.
    field : str, optional
        The parameter the error concerns (default: the quantity's field when there is no ``prefix``,
        else the name the message starts with, ``tips: ...``; None when the message names none).

    Attributes
    ----------
    quantity : handopt.units.Quantity or None
        The quantity, as given.
    prefix : str
        The prefix, as given.
    field : str or None
        The parameter the error concerns, so a caller that exposes the parameter under another name
        (a command-line flag) shows its own name without reading the text.

    See Also
    --------
    HandoptError.describe : the message with the quantity in another unit, named by another name.

    Examples
    --------
    >>> from handopt import HandoptError
    >>> e = HandoptError("tips: expected five links, got 4")
    >>> e.field
    'tips'
    >>> isinstance(e, ValueError)
    True
    """

    def __init__(self, *args, quantity=None, prefix: str = "", field: str | None = None):
        self.quantity, self.prefix = quantity, prefix
        if not args and quantity is not None:
            args = (prefix + quantity.describe(),)
        super().__init__(*args)
        if field is None and quantity is not None and not prefix:
            field = quantity.field
        if field is None and args and isinstance(args[0], str):
            m = _LEADING_FIELD.match(args[0])
            field = m.group(1) if m else None
        self.field = field

    def describe(self, name: str | None = None, unit: str | None = None) -> str:
        """The message, its quantity (if any) named ``name`` in ``unit`` (see :mod:`handopt.units`).

        Parameters
        ----------
        name : str, optional
            The name the quantity is shown under (default: its field).
        unit : str, optional
            The unit its value is shown in (default: SI).

        Returns
        -------
        str
            The message; ``str(self)`` when the error carries no quantity.
        """
        if self.quantity is None:
            return str(self)
        return self.prefix + self.quantity.describe(name, unit)

    def __reduce__(self):  # errors cross process boundaries (study workers) with their quantity
        return (_rebuild, (type(self), self.args, self.quantity, self.prefix, self.field))


def _rebuild(cls, args, quantity, prefix, field=None):
    e = cls.__new__(cls)
    HandoptError.__init__(e, *args, quantity=quantity, prefix=prefix, field=field)
    return e

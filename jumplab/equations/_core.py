"""The :class:`Equation` type: derive (sympy) -> bridge (lambdify) -> evaluate (numpy).

An equation is made by decorating its hand-written, vectorised numpy implementation with
:func:`equation`, naming the sympy builder that derives it from its premise. The builder runs
on first access of :attr:`Equation.expr`, :attr:`Equation.latex`, :attr:`Equation.derivation`
or :attr:`Equation.lambdified`, so sympy is imported only then; calling the equation never
touches sympy.

>>> from jumplab.equations import spring_length
>>> spring_length.name, spring_length.arg_names
('spring_length', ('r', 'theta'))
>>> float(spring_length(0.2, 0.0))
0.4
"""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["Derived", "Equation", "equation", "REGISTRY"]

#: Every equation in the order its module defines it (filled as modules are imported).
REGISTRY: dict[str, Equation] = {}


@dataclass
class Derived:
    """What a sympy builder returns.

    Attributes
    ----------
    lhs : sympy.Symbol or sympy.Matrix
        The quantity the equation gives (the left-hand side shown in its LaTeX).
    expr : sympy.Expr or sympy.Matrix
        The right-hand side, in the numeric call's arguments. A column Matrix for vector
        results, one row per component (x, y[, z]).
    symbols : dict
        Argument name of the numeric call -> its sympy Symbol, or a tuple of component
        Symbols (x, y[, z]) for a vector argument.
    steps : list of (str, sympy object)
        The derivation from the premise, one displayable step at a time.
    """

    lhs: Any
    expr: Any
    symbols: dict[str, Any]
    steps: list[tuple[str, Any]] = field(default_factory=list)


class Equation:
    """One equation of the workbook: its numeric call, its derivation, LaTeX and bridge.

    Calling an Equation runs its hand-written numpy implementation (vectorised, validated).

    Parameters
    ----------
    func : callable
        The numpy implementation; its parameter names are the equation's arguments.
    description : str
        One line saying what the equation gives.
    derive : callable
        The sympy builder: ``derive()`` (or ``derive(dim)`` for equations with vector
        arguments) returning a :class:`Derived`.
    vectors : tuple of str
        The arguments that are vectors with their components on the last axis.
    vector_output : bool
        True when the result is a vector (components on the last axis).
    default_dim : int
        The dimension whose derivation :attr:`expr`, :attr:`latex` and :attr:`derivation` show.
    """

    def __init__(
        self,
        func: Callable[..., Any],
        *,
        description: str,
        derive: Callable[..., Derived],
        vectors: tuple[str, ...] = (),
        vector_output: bool = False,
        default_dim: int = 2,
    ):
        functools.update_wrapper(self, func)
        self._func = func
        self.name: str = func.__name__
        self.description = description
        self._derive = derive
        self._signature = inspect.signature(func)
        # keyword-only parameters are options of the numeric call, not symbols
        self.arg_names: tuple[str, ...] = tuple(
            n for n, p in self._signature.parameters.items()
            if p.kind is not inspect.Parameter.KEYWORD_ONLY
        )
        unknown = set(vectors) - set(self.arg_names)
        if unknown:
            raise TypeError(f"{self.name}: vectors {sorted(unknown)} are not arguments")
        self.vectors: tuple[str, ...] = tuple(vectors)
        self.vector_output = vector_output
        self.default_dim = default_dim
        self._derived: dict[int | None, Derived] = {}
        self._lambdas: dict[int | None, list[Callable[..., Any]]] = {}

    # -- evaluate -------------------------------------------------------------------------
    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        return self._func(*args, **kwargs)

    # -- derive ---------------------------------------------------------------------------
    def derive(self, dim: int | None = None) -> Derived:
        """The cached sympy derivation (for ``dim`` = 2 or 3 when the equation has vectors)."""
        key = self._dim_key(dim)
        if key not in self._derived:
            self._derived[key] = self._derive() if key is None else self._derive(key)
        return self._derived[key]

    def _dim_key(self, dim: int | None) -> int | None:
        if not self.vectors:
            return None
        dim = self.default_dim if dim is None else int(dim)
        if dim not in (2, 3):
            from ..errors import JumpLabError

            raise JumpLabError(f"dim must be 2 or 3, got {dim}")
        return dim

    @property
    def expr(self) -> Any:
        """The sympy expression (right-hand side); a column Matrix for vector results."""
        return self.derive().expr

    @property
    def lhs(self) -> Any:
        """The sympy symbol (or Matrix) for the quantity the equation gives."""
        return self.derive().lhs

    @property
    def symbols(self) -> dict[str, Any]:
        """Argument name -> sympy Symbol (tuple of component Symbols for vectors)."""
        return self.derive().symbols

    @property
    def derivation(self) -> list[tuple[str, Any]]:
        """The derivation from its premise: a list of (explanation, sympy object) steps."""
        return list(self.derive().steps)

    @property
    def eq(self) -> Any:
        """``sympy.Eq(lhs, expr)``."""
        import sympy

        d = self.derive()
        return sympy.Eq(d.lhs, d.expr, evaluate=False)

    @property
    def latex(self) -> str:
        """LaTeX of ``lhs = expr`` (no surrounding dollars)."""
        import sympy

        return sympy.latex(self.eq)

    def _repr_latex_(self) -> str:
        return f"$\\displaystyle {self.latex}$"

    def __repr__(self) -> str:
        return f"<Equation {self.name}({', '.join(self.arg_names)}): {self.description}>"

    # -- bridge ---------------------------------------------------------------------------
    def lambdify(self, dim: int | None = None) -> list[Callable[..., Any]]:
        """Cached ``sympy.lambdify`` (numpy) of each result component, flat argument list.

        The flat argument list is the numeric call's arguments in order, each vector argument
        replaced by its components.
        """
        key = self._dim_key(dim)
        if key not in self._lambdas:
            import sympy

            d = self.derive(key)
            flat: list[Any] = []
            for name in self.arg_names:
                sym = d.symbols[name]
                flat.extend(sym if isinstance(sym, tuple) else (sym,))
            exprs = list(d.expr) if self.vector_output else [d.expr]
            self._lambdas[key] = [sympy.lambdify(flat, e, modules="numpy") for e in exprs]
        return self._lambdas[key]

    @property
    def lambdified(self) -> Callable[..., Any]:
        """The symbolic expression as a numpy function with the numeric call's signature.

        Vector arguments carry components on their last axis, as in the numeric call; a
        vector argument given as ``None`` stands for the zero vector. No validation is done:
        this is the reference the hand-written call is tested against.
        """
        self.lambdify()  # build (and cache) now, so the first call is not the slow one
        return self._evaluate_symbolic

    def _evaluate_symbolic(self, *args: Any, **kwargs: Any) -> Any:
        bound = self._signature.bind(*args, **kwargs)
        bound.apply_defaults()
        values = dict(bound.arguments)
        dim = None
        for name in self.vectors:
            if values[name] is not None:
                dim = np.shape(values[name])[-1]
                break
        flat: list[np.ndarray] = []
        for name in self.arg_names:
            v = values[name]
            if name in self.vectors:
                a = np.zeros(dim) if v is None else np.asarray(v, dtype=float)
                flat.extend(np.moveaxis(a, -1, 0))
            else:
                flat.append(np.asarray(v, dtype=float))
        outs = [np.asarray(f(*flat), dtype=float) for f in self.lambdify(dim)]
        shaped = np.broadcast_arrays(*outs, *flat)[: len(outs)]
        if self.vector_output:
            return np.stack(shaped, axis=-1)
        return shaped[0]


def equation(
    *,
    description: str,
    derive: Callable[..., Derived],
    vectors: tuple[str, ...] = (),
    vector_output: bool = False,
) -> Callable[[Callable[..., Any]], Equation]:
    """Decorator turning a numpy implementation into a registered :class:`Equation`."""

    def wrap(func: Callable[..., Any]) -> Equation:
        eq = Equation(
            func,
            description=description,
            derive=derive,
            vectors=vectors,
            vector_output=vector_output,
        )
        if eq.name in REGISTRY:
            raise TypeError(f"equation {eq.name!r} is defined twice")
        REGISTRY[eq.name] = eq
        return eq

    return wrap

"""Show an equation's derivation in a notebook: the sympy steps, the LaTeX, then numbers.

:func:`derivation` wraps a :class:`jumplab.equations.Equation` in an object that Jupyter renders
as Markdown with display maths: one line of explanation and one formula per step of
``eq.derivation``, then the result ``eq.latex``. Given example arguments it also evaluates the
numeric call and the lambdified symbolic form on them, so the student sees the equation give
numbers and the two layers agree.

>>> from jumplab import equations as eq
>>> d = derivation(eq.spring_length, r=0.12, theta=1.0)
>>> "2 r \\\\cos" in d.markdown() or "\\\\cos" in d.markdown()
True
>>> round(float(d.value), 4)
0.2106
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["Derivation", "derivation", "equation_table"]


def _symbolic_args(equation: Any, args: dict) -> dict:
    """Arguments for the symbolic form: a velocity vector given where the symbolic form takes
    a scalar speed (``kinetic_energy(m, v)``) is passed as its length, so both layers answer
    the same question.

    >>> from jumplab import equations as eq
    >>> _symbolic_args(eq.kinetic_energy, {"m": 2.0, "v": [3.0, 4.0]})["v"]
    5.0
    """
    vectors = set(getattr(equation, "vectors", ()))
    out = {}
    for name, value in args.items():
        a = np.asarray(value, dtype=float) if not isinstance(value, str) else None
        if (a is not None and name not in vectors and a.ndim >= 1 and a.shape[-1] in (2, 3)
                and name in ("v", "v0")):
            out[name] = float(np.linalg.norm(a)) if a.ndim == 1 else np.linalg.norm(a, axis=-1)
        else:
            out[name] = value
    return out


class Derivation:
    """An equation's steps, result and (optionally) a worked number, as Markdown."""

    def __init__(self, equation: Any, steps: bool = True, **args: Any):
        self.equation = equation
        self.steps = steps
        self.args = args
        self.value = equation(**args) if args else None
        self.symbolic_value = (equation.lambdified(**_symbolic_args(equation, args))
                               if args else None)

    def markdown(self) -> str:
        import sympy as sp

        eqn = self.equation
        lines = [f"**`{eqn.name}`**: {eqn.description}", ""]
        if self.steps:
            for i, (text, obj) in enumerate(eqn.derivation, 1):
                lines.append(f"{i}. {text}")
                lines.append("")
                lines.append(f"$$ {sp.latex(obj)} $$")
                lines.append("")
        lines.append("Result:")
        lines.append("")
        lines.append(f"$$ {eqn.latex} $$")
        if self.args:
            shown = ", ".join(f"{k} = {_fmt(v)}" for k, v in self.args.items())
            lines.append("")
            lines.append(f"With {shown}: numeric call **{_fmt(self.value)}**, lambdified "
                         f"symbolic form {_fmt(self.symbolic_value)}.")
        return "\n".join(lines)

    def _repr_markdown_(self) -> str:
        return self.markdown()

    def __repr__(self) -> str:
        return f"<Derivation of {self.equation.name}: {len(self.equation.derivation)} steps>"


def _fmt(v: Any) -> str:
    a = np.asarray(v, dtype=float) if v is not None else None
    if a is None:
        return "-"
    if a.ndim == 0:
        return f"{float(a):.6g}"
    return np.array2string(a, precision=4, separator=", ")


def derivation(equation: Any, steps: bool = True, **args: Any) -> Derivation:
    """The derivation of ``equation`` for display; ``args`` evaluate it on an example."""
    return Derivation(equation, steps=steps, **args)


class _Table:
    def __init__(self, equations: list[Any]):
        self.equations = equations

    def markdown(self) -> str:
        rows = ["| equation | what it gives | LaTeX |", "|---|---|---|"]
        for e in self.equations:
            rows.append(f"| `{e.name}` | {e.description} | ${e.latex}$ |")
        return "\n".join(rows)

    def _repr_markdown_(self) -> str:
        return self.markdown()


def equation_table(equations: list[Any]) -> _Table:
    """A Markdown table of several equations: name, description and LaTeX."""
    return _Table(list(equations))

"""A tiny text-table formatter shared by the benchmarks."""

from __future__ import annotations


def format_table(headers: list[str], rows: list[list[object]]) -> str:
    """Format rows as a Markdown table; floats get 4 significant digits.

    >>> print(format_table(["a", "b"], [[1, 2.5]]))
    | a | b   |
    |---|-----|
    | 1 | 2.5 |
    """

    def cell(v: object) -> str:
        if isinstance(v, float):
            return f"{v:.4g}"
        return str(v)

    text = [[cell(v) for v in row] for row in rows]
    widths = [max(len(h), *(len(r[i]) for r in text)) if text else len(h)
              for i, h in enumerate(headers)]

    def line(vals: list[str]) -> str:
        return "| " + " | ".join(v.ljust(w) for v, w in zip(vals, widths, strict=True)) + " |"

    sep = "|" + "|".join("-" * (w + 2) for w in widths) + "|"
    return "\n".join([line(headers), sep, *(line(r) for r in text)])

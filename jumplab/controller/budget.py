"""The energy budget of a jump: what the muscles store and what the takeoff costs.

The seed's energy method compares the elastic energy stored in the crouch with the kinetic
energy of the takeoff, E_elastic >= ½ M |v0|². A fuller budget also pays for the potential
energy the CoM gains while the legs extend, E_elastic >= ½ M |v0|² + M g Δh_thrust: the seed's
check passes crouches that are too shallow by exactly M g Δh_thrust.

>>> b = EnergyBudget.from_takeoff(elastic=500.0, mass=70.0, velocity=[2.0, 3.0],
...                              rise=0.3, g=9.81)
>>> round(b.kinetic, 1), round(b.potential, 1), b.covers_kinetic, b.covers_full
(455.0, 206.0, True, False)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import equations as eq

__all__ = ["EnergyBudget"]


@dataclass(frozen=True)
class EnergyBudget:
    """Energy budget of the push, joules.

    Attributes
    ----------
    elastic : float
        Elastic energy stored in the windup pose, Σ ½ k Δ².
    kinetic : float
        ½ M |v_takeoff|² of the CoM at takeoff (from rest; with a moving start the change
        ½ M (|v_takeoff|² - |v_initial|²)).
    potential : float
        M g Δh: potential energy the CoM gains between the windup pose and takeoff.
    remaining : float
        Elastic energy still stored at takeoff.
    """

    elastic: float
    kinetic: float
    potential: float
    remaining: float = 0.0

    @classmethod
    def from_takeoff(cls, *, elastic: float, mass: float, velocity, rise: float,
                     g: float = 9.81, v_initial=None, remaining: float = 0.0) -> EnergyBudget:
        """Budget from the stored energy, the takeoff velocity and the CoM rise of the push."""
        v = np.asarray(velocity, dtype=float)
        kin = float(eq.kinetic_energy(mass, v))
        if v_initial is not None:
            vi = np.asarray(v_initial, dtype=float)
            kin -= 0.5 * mass * float(vi @ vi)
        return cls(elastic=float(elastic), kinetic=kin, potential=float(mass * g * rise),
                   remaining=float(remaining))

    @property
    def required_seed(self) -> float:
        """The seed's requirement: the kinetic energy."""
        return self.kinetic

    @property
    def required_full(self) -> float:
        """Kinetic plus potential energy of the push."""
        return self.kinetic + self.potential

    @property
    def covers_kinetic(self) -> bool:
        """The seed's check, E_elastic >= ½ M v²."""
        return bool(self.elastic >= self.kinetic * (1 - 1e-9))

    @property
    def covers_full(self) -> bool:
        """The fuller check, E_elastic >= ½ M v² + M g Δh."""
        return bool(self.elastic >= self.required_full * (1 - 1e-9))

    @property
    def shortfall_full(self) -> float:
        """How much the fuller budget lacks (0 when covered), J."""
        return max(0.0, self.required_full - self.elastic)

    @property
    def efficiency(self) -> float:
        """Share of the stored energy that becomes kinetic plus potential energy."""
        return (self.required_full / self.elastic) if self.elastic > 0 else float("nan")

    def table(self) -> str:
        """The budget as text lines."""
        rows = [
            ("elastic stored", self.elastic),
            ("kinetic at takeoff", self.kinetic),
            ("potential gained in the push", self.potential),
            ("kinetic + potential", self.required_full),
        ]
        out = [f"{name:<30s}{value:10.1f} J" for name, value in rows]
        out.append(f"{'seed check (E >= KE)':<30s}{'yes' if self.covers_kinetic else 'no':>10s}")
        out.append(f"{'full check (E >= KE + PE)':<30s}{'yes' if self.covers_full else 'no':>10s}")
        if not self.covers_full:
            out.append(f"{'fuller budget lacks':<30s}{self.shortfall_full:10.1f} J")
        return "\n".join(out)

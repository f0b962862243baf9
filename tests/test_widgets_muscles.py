"""The muscle panels of notebooks 02 and 03: every slider moves the result and the plot."""

from __future__ import annotations

import numpy as np
import pytest

from jumplab.widgets.muscles import (
    CalibrationPanel,
    SpringPanel,
    TorquePanel,
    energy_speed_model,
    muscle_geometry,
)
from jumplab.widgets.testing import move_every_slider


def test_spring_panel_sliders():
    p = SpringPanel(render=False)
    changed = move_every_slider(p)
    assert "length" in changed["theta"] and "energy" in changed["k"]
    assert "length" not in changed["k"]


def test_spring_panel_values_match_the_closed_form():
    p = SpringPanel(render=False)
    p.set(theta=90.0, r=0.1, k=5000.0)
    d = 0.2 - 0.2 * np.cos(np.pi / 4)
    assert p.result["length"] == pytest.approx(0.2 * np.cos(np.pi / 4))
    assert p.result["energy"] == pytest.approx(2500 * d * d)
    assert p.result["force"] == pytest.approx(5000 * d)
    p.set(theta=0.0)
    assert p.result["seed_undefined"] and p.result["compression"] == 0.0


def test_spring_panel_draws_the_moment_arm():
    g = muscle_geometry(0.1, np.pi / 2)
    assert np.linalg.norm(g["arm_foot"]) == pytest.approx(0.1 * np.sin(np.pi / 4))
    assert np.linalg.norm(g["anchors"][1]) == pytest.approx(0.1)


def test_torque_panel_sliders():
    p = TorquePanel(render=False)
    changed = move_every_slider(p)
    assert "angular_acceleration" in changed["mass"]
    assert "angular_acceleration" in changed["length"]
    assert "true_torque" in changed["theta"]


def test_torque_panel_ratio_is_the_half_angle_sine():
    p = TorquePanel(render=False)
    for deg in (10.0, 90.0, 150.0):
        p.set(theta=deg)
        assert p.result["true_torque"] / p.result["seed_torque"] == pytest.approx(
            np.sin(np.radians(deg) / 2))


def test_calibration_panel_slider_and_ranges():
    p = CalibrationPanel(speed_of_k=energy_speed_model(70.0, (0.07, 0.07)), render=False)
    move_every_slider(p)
    p.set(k=100000.0)
    v = p.result["speed"]
    assert p.result["long"] == pytest.approx(v * v / 9.81)
    assert p.result["long"] == pytest.approx(2 * p.result["vertical"])
    assert p.result["in_seed_long"] and p.result["in_seed_vertical"]


def test_energy_speed_model_grows_like_sqrt_k():
    v = energy_speed_model(70.0, (0.07, 0.07))
    assert v(4e5) == pytest.approx(2 * v(1e5))
    lifted = energy_speed_model(70.0, (0.07, 0.07), lift=10.0)
    assert lifted(1e5) == 0.0   # the budget is used up by the lift: no speed, no NaN


def test_panel_renders_into_its_output():
    p = SpringPanel()
    assert p.output.outputs and "image/png" in p.output.outputs[0]["data"]
    n = len(p.png())
    p.sliders["theta"].value = 120.0
    assert p.output.outputs and len(p.png()) > 0 and n > 0


def test_derivation_shows_one_number_for_a_velocity_vector():
    """A scalar-speed equation given a velocity vector: the numeric call and the symbolic form
    agree on one number (not one per component)."""
    from jumplab import equations as eq
    from jumplab.widgets.derivation import derivation

    d = derivation(eq.kinetic_energy, m=70.0, v=[2.4, 2.5])
    assert np.shape(d.symbolic_value) == np.shape(d.value) == ()
    assert float(d.symbolic_value) == pytest.approx(float(d.value), rel=1e-12)

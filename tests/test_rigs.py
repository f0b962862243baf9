"""Default rigs built from Winter's tables."""

from __future__ import annotations

import numpy as np
import pytest

import jumplab as jl
from jumplab.rigs import DEFAULT_STIFFNESS, WINTER

NAMES = {"pelvis", "spine", "head", "shoulder_l", "elbow_l", "shoulder_r", "elbow_r", "hip_l",
         "knee_l", "ankle_l", "toe_l", "hip_r", "knee_r", "ankle_r", "toe_r"}


@pytest.mark.parametrize("build", [jl.humanoid_2d, jl.humanoid_3d])
@pytest.mark.parametrize(("height", "mass"), [(1.75, 70.0), (1.5, 48.0), (2.0, 110.0)])
def test_mass_height_com(build, height, mass):
    rig = build(height=height, mass=mass)
    assert set(rig.names) == NAMES
    assert rig.root.name == "pelvis"
    np.testing.assert_allclose(rig.masses.sum(), mass, rtol=1e-12)
    np.testing.assert_allclose(rig.height, height, rtol=1e-12)
    com = rig.com()
    # Standing CoM at about 0.55 of height (anthropometric range 0.53-0.58).
    assert 0.53 < com[1] / height < 0.58
    # soles on y = 0, feet centred on the origin
    cp = rig.contact_points()
    np.testing.assert_allclose(cp[:, 1], 0.0, atol=1e-12)
    np.testing.assert_allclose(0.5 * (cp.min(0) + cp.max(0)), 0.0, atol=1e-12)
    if rig.dim == 3:
        np.testing.assert_allclose(com[2], 0.0, atol=1e-12)


def test_winter_fractions():
    m = WINTER["mass"]
    legs = 2 * (m["foot"] + m["shank"] + m["thigh"])
    np.testing.assert_allclose(legs + m["hat"], 1.0)
    hat = m["pelvis"] + m["trunk"] + m["head"] + 2 * (m["upper_arm"] + m["forearm_hand"])
    np.testing.assert_allclose(hat, m["hat"])
    rig = jl.humanoid_2d()
    L = WINTER["length"]
    kin = rig.fk()
    y = dict(zip(rig.names, kin.positions[:, 1], strict=True))
    np.testing.assert_allclose(y["ankle_l"], L["ankle_height"] * 1.75)
    np.testing.assert_allclose(y["knee_l"] - y["ankle_l"], L["shank"] * 1.75)
    np.testing.assert_allclose(y["hip_l"] - y["knee_l"], L["thigh"] * 1.75)
    cp = rig.contact_points()
    np.testing.assert_allclose(cp[:, 0].max() - cp[:, 0].min(), L["foot"] * 1.75)
    np.testing.assert_allclose(rig.joint("knee_l").mass, m["shank"] * 70)


def test_3d_structure():
    rig = jl.humanoid_3d()
    n = {j.name: j.n_dof for j in rig.joints}
    assert n["hip_l"] == 3 and n["knee_l"] == 1 and n["ankle_l"] == 2 and n["toe_l"] == 1
    assert n["spine"] == 3 and n["shoulder_r"] == 3 and n["elbow_r"] == 1
    kin = rig.fk()
    z = dict(zip(rig.names, kin.positions[:, 2], strict=True))
    assert z["hip_l"] < 0 < z["hip_r"]  # z to the character's right
    np.testing.assert_allclose(z["hip_r"] - z["hip_l"], 0.5 * WINTER["length"]["hip_width"] * 1.75)
    feet = {c.foot for c in rig.contacts}
    assert feet == {"l", "r"} and len(rig.contacts) == 8
    # support region has real area in x-z
    cp = rig.contact_points()
    assert np.ptp(cp[:, 0]) > 0.2 and np.ptp(cp[:, 2]) > 0.2


@pytest.mark.parametrize("build", [jl.humanoid_2d, jl.humanoid_3d])
def test_flexion_signs(build):
    rig = build()
    rest = rig.fk()
    i = rig.index

    def moved(dof, angle=0.5):
        q = np.zeros(rig.n_dof)
        q[rig.dof_index(dof)] = angle
        return rig.fk(q)

    # hip flexion swings the knee forward; knee flexion sends the ankle back
    assert moved("hip_l").positions[i("knee_l"), 0] > rest.positions[i("knee_l"), 0] + 0.1
    assert moved("knee_l").positions[i("ankle_l"), 0] < rest.positions[i("ankle_l"), 0] - 0.1
    # ankle dorsiflexion lifts the toes, shoulder flexion brings the elbow forward
    assert moved("ankle_l").positions[i("toe_l"), 1] > rest.positions[i("toe_l"), 1] + 0.02
    assert moved("shoulder_r").positions[i("elbow_r"), 0] > rest.positions[i("elbow_r"), 0]
    assert moved("spine").positions[i("head"), 0] > rest.positions[i("head"), 0] + 0.1
    assert moved("elbow_r").tips[i("elbow_r"), 0] > rest.tips[i("elbow_r"), 0] + 0.1
    if rig.dim == 3:
        # abduction moves each foot away from the midline
        assert moved("hip_l.abd").positions[i("ankle_l"), 2] < rest.positions[i("ankle_l"), 2]
        assert moved("hip_r.abd").positions[i("ankle_r"), 2] > rest.positions[i("ankle_r"), 2]


def test_legs_and_muscles():
    for rig in (jl.humanoid_2d(), jl.humanoid_3d()):
        assert [leg.side for leg in rig.legs] == ["l", "r"]
        assert rig.leg("r").toe == "toe_r"
        crossed = sorted(m.joints[1] for m in rig.muscles)
        assert crossed == sorted(f"{j}_{s}" for j in ("hip", "knee", "ankle") for s in "lr")
        knee = next(m for m in rig.muscles if m.name == "knee_l")
        assert knee.k == DEFAULT_STIFFNESS["knee"]


def test_stiffness_scales_with_body():
    big = jl.humanoid_2d(height=1.75, mass=140.0)
    np.testing.assert_allclose([m.k for m in big.muscles],
                               [2 * m.k for m in jl.humanoid_2d().muscles])
    custom = jl.humanoid_2d(stiffness={"knee": 1000.0})
    assert {m.k for m in custom.muscles if m.joints[1].startswith("knee")} == {1000.0}


@pytest.mark.parametrize(("kw", "field"), [({"height": -1.0}, "height"),
                                           ({"height": float("nan")}, "height"),
                                           ({"mass": 0.0}, "mass")])
def test_bad_body(kw, field):
    with pytest.raises(jl.RigError) as info:
        jl.humanoid_3d(**kw)
    assert info.value.field == field


@pytest.mark.parametrize(("kw", "field"), [({"height": "tall"}, "height"),
                                           ({"mass": None}, "mass")])
def test_non_numeric_body_refused(kw, field):
    with pytest.raises(jl.RigError, match="must be a number") as info:
        jl.humanoid_2d(**kw)
    assert info.value.field == field

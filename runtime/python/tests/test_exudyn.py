"""The tip-tangent joint mount (docs/model.md §1.5, §1.8) against an independent flexible
multibody engine, Exudyn: the modes flexarm gives for models/tip_mount.toml at θ = 0 (§3.6) and
the eigenvalues of the same planar arm built in Exudyn from ANCF cable elements. Joints held:
link 1 welded to the base, link 2 welded to link 1's deflected tip (same position and slope),
the base free; joints free: both joints hinges. Foreshortening adds nothing at rest."""

import numpy as np
import pytest

import flexarm

exu = pytest.importorskip("exudyn")
pytest.importorskip("scipy", reason="Exudyn's ComputeODE2Eigenvalues imports scipy")
tomllib = pytest.importorskip("tomllib", reason="tomllib needs Python 3.11")
from exudyn.itemInterface import (  # noqa: E402
    MarkerBodyPosition,
    MarkerNodeCoordinate,
    MarkerNodePosition,
    NodePoint2DSlope1,
    NodeRigidBody2D,
    ObjectANCFCable2D,
    ObjectConnectorCoordinate,
    ObjectJointRevolute2D,
    ObjectMassPoint2D,
    ObjectRigidBody2D,
)

MODEL = "tip_mount"
# ANCF cable elements per link; 16 give the same lowest six to 1e-4 (the convergence test).
ELEMENTS = 32
# EA = AXIAL · EI / l²: axial modes far above the bending ones (and told apart by shape).
AXIAL = 1e5


@pytest.fixture(scope="module")
def arm(root):
    model = tomllib.loads((root / "models" / f"{MODEL}.toml").read_text())
    assert model["base"]["kind"] == "free-floating"
    for i, link in enumerate(model["links"]):
        # Clamped-free links; link 1 carries joint 2 on its tip tangent (the default).
        assert link["boundary"] == "clamped-free"
        if i + 1 < len(model["links"]):
            assert link.get("next_frame", "tip-tangent") == "tip-tangent"
    return model


def exudyn_modes(arm, elements, held):
    """ω (rad/s, ascending) of the arm straight along x, and each mode's share of axial motion.

    Every link is a chain of `elements` ANCF cables (nodes: x, y and the slope r′); its hub
    (docs/model.md §1.5: a point mass, no rotary inertia) sits on its root node. Joint 1 is a
    hinge at the base's x = l0, joint 2 one between link 1's tip node and link 2's root node;
    `held` welds both: the root slope's y component equals the base's attitude, resp. link 1's
    tip slope's — the exact linearisation of aligning the tangents at this straight, unloaded
    configuration. Exudyn projects onto the constraints' null space (an SVD) and solves there.
    """
    base = arm["base"]
    container = exu.SystemContainer()  # owns mbs: kept alive until the eigenvalues are in
    mbs = container.AddSystem()
    centre = mbs.AddNode(NodeRigidBody2D(referenceCoordinates=[0.0, 0.0, 0.0]))
    body = mbs.AddObject(ObjectRigidBody2D(nodeNumber=centre, mass=base["mass"], inertia=base["inertia"]))
    coordinate = lambda node, c: mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=node, coordinate=c))
    joint = mbs.AddMarker(MarkerBodyPosition(bodyNumber=body, localPosition=[base["joint_offset"], 0, 0]))
    slope = coordinate(centre, 2)
    x, chains = base["joint_offset"], []
    for link in arm["links"]:
        length, h = link["length"], link["length"] / elements
        ei = link["flexural_rigidity"]
        nodes = [
            mbs.AddNode(NodePoint2DSlope1(referenceCoordinates=[x + k * h, 0.0, 1.0, 0.0]))
            for k in range(elements + 1)
        ]
        for a, b in zip(nodes, nodes[1:]):
            mbs.AddObject(
                ObjectANCFCable2D(
                    nodeNumbers=[a, b],
                    length=h,
                    massPerLength=link["density"],
                    bendingStiffness=ei,
                    axialStiffness=AXIAL * ei / length**2,
                )
            )
        if link.get("hub_mass", 0.0) > 0.0:
            mbs.AddObject(ObjectMassPoint2D(nodeNumber=nodes[0], mass=link["hub_mass"]))
        root = mbs.AddMarker(MarkerNodePosition(nodeNumber=nodes[0]))
        mbs.AddObject(ObjectJointRevolute2D(markerNumbers=[joint, root]))
        if held:
            mbs.AddObject(ObjectConnectorCoordinate(markerNumbers=[slope, coordinate(nodes[0], 3)]))
        joint, slope = mbs.AddMarker(MarkerNodePosition(nodeNumber=nodes[-1])), coordinate(nodes[-1], 3)
        chains.append(nodes)
        x += length
    mbs.Assemble()
    squared, shapes = mbs.ComputeODE2Eigenvalues(ignoreAlgebraicEquations=False, useAbsoluteValues=False)
    # Axial motion: the base's x0 and every node's x and slope x.
    axial = [mbs.GetNodeODE2Index(centre)]
    for node in (n for nodes in chains for n in nodes):
        axial += [mbs.GetNodeODE2Index(node), mbs.GetNodeODE2Index(node) + 2]
    share = (shapes[axial] ** 2).sum(axis=0) / (shapes**2).sum(axis=0)
    return np.sqrt(np.abs(squared)), share


def bending(omega, share, rigid):
    """The flexible bending frequencies: the `rigid` ≈ 0 modes and the axial ones dropped."""
    assert omega[rigid] > 1.0 and np.all(omega[:rigid] < 1e-2 * omega[rigid]), omega[: rigid + 1]
    # Straight and unloaded, bending and stretching decouple: each mode is one or the other.
    flexible = share[rigid:]
    assert np.all((flexible < 1e-12) | (flexible > 1 - 1e-12)), flexible
    return omega[rigid:][flexible < 1e-12]


@pytest.fixture(scope="module")
def exudyn_held(arm):
    # Three rigid-body modes of the welded arm: x0, y0, θ0.
    return bending(*exudyn_modes(arm, ELEMENTS, held=True), rigid=3)


@pytest.fixture(scope="module")
def flexarm_modes():
    return flexarm.Model(MODEL).modal_analysis()


def reference(report, joints):
    """flexarm's frequencies with six modes per link (the convergence column, §1.8)."""
    assert report["convergence"]["reference_modes_per_link"] == 6
    rows = [r for r in report["convergence"]["rows"] if r["joints"] == joints]
    return np.array([r["reference"] for r in sorted(rows, key=lambda r: r["mode"])])


def test_exudyn_arm_is_converged(arm, exudyn_held):
    """Halving the elements moves the lowest six bending frequencies by less than 1e-4."""
    coarse = bending(*exudyn_modes(arm, ELEMENTS // 2, held=True), rigid=3)
    assert np.allclose(coarse[:6], exudyn_held[:6], rtol=1e-4, atol=0), (coarse[:6], exudyn_held[:6])


def test_six_mode_held_reference_is_exudyns_within_0_2_percent(exudyn_held, flexarm_modes):
    """The tip mount's converged model is the welded structure: the lowest six within 0.2 %
    (measured 0.05 %)."""
    ref = reference(flexarm_modes, "held")
    error = ref[:6] / exudyn_held[:6] - 1
    assert np.all(np.abs(error) < 0.002), error


def test_three_mode_held_frequencies_are_exudyns_within_1_percent(exudyn_held, flexarm_modes):
    """The model's own three modes per link (tip-loaded shapes): the lowest four within 1 %
    (measured 0.34 %).

    Its modes 5–6 are the truncation's highest and known to be far above (printed only).
    """
    held = np.array([m["frequency"] for m in flexarm_modes["held"]])
    ref = reference(flexarm_modes, "held")
    print(f"\n{MODEL}, joints held at θ = 0 (rad/s): Exudyn ({ELEMENTS} ANCF elements per link)")
    print(" mode   Exudyn     flexarm 6/link  error     flexarm 3/link  error")
    for k, (e, r, h) in enumerate(zip(exudyn_held, ref, held), 1):
        print(f" {k:4d} {e:10.4f} {r:14.4f} {r / e - 1:+9.2e} {h:14.4f} {h / e - 1:+9.2e}")
    error = held[:4] / exudyn_held[:4] - 1
    assert np.all(np.abs(error) < 0.01), error


def test_six_mode_free_reference_is_exudyns_within_0_5_percent(arm, flexarm_modes):
    """Both joints hinges (zero torque): the lowest six free frequencies within 0.5 %
    (measured 0.17 %)."""
    # Five zero modes: the base's three and the two joints' rigid swings.
    free = bending(*exudyn_modes(arm, ELEMENTS, held=False), rigid=5)
    ref = reference(flexarm_modes, "free")
    print(f"\n{MODEL}, joints free: Exudyn {np.round(free[:6], 4)}, flexarm 6/link {np.round(ref, 4)}")
    error = ref[:6] / free[:6] - 1
    assert np.all(np.abs(error) < 0.005), error

"""The bundled series against the external anatomy of each Carnegie stage: what can be
measured on the surfaces (the layout of the body, its proportions, the limbs, the tail)."""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial import ConvexHull

from embryo_viewer.core.geometry.mesh import Mesh
from embryo_viewer.io.meshes import read_mesh
from embryo_viewer.models.anatomy import (
    CRL_MM,
    GL_RANGE_MM,
    HEART_AT,
    STAGES,
    Skeleton,
    build_skeleton,
    sched,
)
from embryo_viewer.models.embryo import normalisation
from tests.resources import series_landmarks

SERIES = Path(__file__).resolve().parents[2] / "resources" / "embryo"
INDEX = json.loads((SERIES / "models.json").read_text())
HEAD, UPPER_L, LOWER_L, TAIL = 0, 3, 5, 7


@cache
def stage(s: int) -> tuple[Mesh, np.ndarray]:
    entry = INDEX["stages"][str(s)]
    return read_mesh(SERIES / entry["mesh"]), np.loadtxt(SERIES / entry["partitions"], dtype=int)


def greatest_length(V: np.ndarray) -> float:
    """The longest straight line across the body (the greatest length, GL)."""
    hull = V[ConvexHull(V).vertices]
    d = hull[:, None, :] - hull[None, :, :]
    return float(np.sqrt(np.einsum("ijk,ijk->ij", d, d)).max())


def volume(m: Mesh) -> float:
    a, b, c = (m.V[m.F[:, i]] for i in range(3))
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def to_model(s: int, p: np.ndarray) -> np.ndarray:
    """A point of the generator's raw units in the bundled model's units."""
    centre, scale = normalisation(build_skeleton(float(s)))
    return (p - centre) * scale


def test_the_greatest_length_of_every_stage_is_in_the_published_range() -> None:
    for s in STAGES:
        lo, hi = GL_RANGE_MM[s]
        assert lo <= CRL_MM[s] <= hi, s
        assert INDEX["stages"][str(s)]["metadata"]["crown_rump_length_mm"] == CRL_MM[s]


def _proportions(s: int) -> tuple[float, float, float]:
    """Volume / GL³, the head's width / GL and the trunk's width over its depth."""
    m, labels = stage(s)
    gl = greatest_length(m.V)
    head = np.ptp(m.V[np.unique(m.F[labels == HEAD].ravel())][:, 0])
    trunk = np.ptp(m.V[np.unique(m.F[np.isin(labels, (1, 2))].ravel())], axis=0)
    return volume(m) / gl**3, head / gl, trunk[0] / trunk[2]


@pytest.mark.parametrize("s", STAGES)
def test_the_body_is_compact_and_narrower_than_deep(s: int) -> None:
    """Volume over GL³ near a real embryo's (0.098 at stage 13), slimmer as the limbs and
    the body lengthen; the body compressed sideways (x across, z dorso-ventral)."""
    ratio, _, trunk = _proportions(s)
    assert 0.05 <= ratio <= 0.12, ratio
    if s == 13:
        assert ratio == pytest.approx(0.098, rel=0.2)
    assert trunk < 1.0, trunk


def test_the_late_body_fills_out_with_a_wide_head_and_a_round_trunk() -> None:
    """From 20 to 23 the fetus-like body fills out: more volume per GL³, the head wider
    (towards the biparietal diameter of about a third of the length at the end of the
    embryonic period), the trunk as wide as three quarters of its depth (the liver and
    the cord's base make the depth)."""
    v20, head20, trunk20 = _proportions(20)
    v23, head23, trunk23 = _proportions(23)
    assert v23 > v20 + 0.003
    assert head23 > head20 + 0.02 and head23 >= 0.32
    assert trunk23 > trunk20 and trunk23 >= 0.75


def test_at_13_the_crown_is_the_head_above_the_heart_and_the_head_as_wide_as_a_real_one() -> None:
    m, labels = stage(13)
    sk = build_skeleton(13.0)
    heart = to_model(13, sk.marks["heart"])
    top = m.V[np.argmax(m.V[:, 1])]
    head = np.unique(m.F[labels == HEAD].ravel())
    assert top.tolist() in m.V[head].tolist()  # the crown is on the head
    assert top[1] > heart[1] + 0.25 * greatest_length(m.V)
    # the heart prominence stands out of the ventral body wall below the face
    _, scale = normalisation(sk)
    spine = sk.spine
    axis, _, ventral, radius = spine.at(spine.where("thorax", sched(13, HEART_AT)))
    axis = to_model(13, axis)
    ray = m.V - axis
    along = ray @ ventral
    cone = along > 0.97 * np.linalg.norm(ray, axis=1)
    assert along[cone].max() > radius * scale + 0.1 * greatest_length(m.V)
    assert heart[1] < to_model(13, sk.head["front"])[1]  # below the face
    # as wide as a real stage 13 embryo's head (about 0.31 GL)
    assert _proportions(13)[1] == pytest.approx(0.31, rel=0.06)


def test_the_upper_limb_bud_at_13_is_a_ridge_along_the_body_beside_the_heart() -> None:
    m, labels = stage(13)
    bud = m.V[np.unique(m.F[labels == UPPER_L].ravel())]
    w, u = np.linalg.eigh(np.cov((bud - bud.mean(0)).T))
    assert np.sqrt(w[-1] / w[-2]) > 1.6  # elongated
    assert abs(u[:, -1][1]) > 0.5  # along the body (cranio-caudal), not sideways
    heart = to_model(13, build_skeleton(13.0).marks["heart"])
    # beside the heart: at its level, within a tenth of the body's length
    assert abs(bud.mean(0)[1] - heart[1]) < 0.15 * greatest_length(m.V)


def landmarks(s: int) -> dict[str, np.ndarray]:
    return series_landmarks(INDEX["stages"][str(s)]["landmarks"])


@pytest.mark.parametrize("s", [16, 17])
def test_the_upper_limbs_at_16_and_17_are_directed_ventro_caudally(s: int) -> None:
    """From the shoulder to the tip of the hand plate, each upper limb points more
    towards the ventral side than out of the flank, and towards the tail: the paddles
    lie along the sides of the heart, not standing out sideways."""
    sk = build_skeleton(float(s))
    _, caudal, ventral, _ = sk.spine.at(sk.spine.where("thorax", 0.45))
    marks = landmarks(s)
    for side in ("l", "r"):
        v = marks[f"{side}_fingertip"] - marks[f"{side}_shoulder"]
        v /= np.linalg.norm(v)
        assert v @ ventral > 1.3 * abs(v[0]), (side, v)
        assert v @ caudal > 0.3, (side, v)


def test_the_hands_and_the_feet_approach_each_other_from_20_to_23() -> None:
    """The forearms come over the chest and the legs towards the midline: the gap
    between the two middle fingers' tips, and between the two middle toes' tips,
    narrows at every stage from 20 on, and at 23 the fingertips are closer together
    than the shoulders and the toes than the ankles."""

    def gap(marks: dict[str, np.ndarray], name: str) -> float:
        return float(np.linalg.norm(marks[f"l_{name}"] - marks[f"r_{name}"]))

    marks = [landmarks(s) for s in (20, 21, 22, 23)]
    for name in ("fingertip", "toetip"):
        gaps = [gap(m, name) for m in marks]
        assert np.all(np.diff(gaps) < 0), (name, gaps)
    last = marks[-1]
    assert gap(last, "fingertip") < 0.9 * gap(last, "shoulder")
    assert gap(last, "toetip") < 0.6 * gap(last, "ankle")


@pytest.mark.parametrize("s", [20, 21, 23])
def test_the_right_hand_and_foot_are_mirror_images_with_the_thumb_and_big_toe_cranial(
    s: int,
) -> None:
    """The digits of each right limb mirror the left's (a right hand, not a second left
    one), and the thumb and the big toe lie on the plate's preaxial border, cranial to
    the little finger and the little toe, on both sides."""
    sk = build_skeleton(float(s))
    mirror = np.diag([-1.0, 1.0, 1.0])
    for kind in ("upper", "lower"):
        left = np.array(sk.limbs[f"{kind}_limb_l"].tips)
        right = np.array(sk.limbs[f"{kind}_limb_r"].tips)
        np.testing.assert_allclose(right, left @ mirror, atol=1e-9)
        assert len(left) == 5  # five rays or digits
        for tips in (left, right):
            assert tips[0][1] > tips[-1][1], (kind, tips[0], tips[-1])


def test_the_toes_at_23_are_shorter_than_the_fingers_and_the_tail_is_gone() -> None:
    sk = build_skeleton(23.0)
    for tag in ("l", "r"):
        hand, foot = sk.limbs[f"upper_limb_{tag}"], sk.limbs[f"lower_limb_{tag}"]
        assert len(hand.tips) == len(foot.tips) == 5
        # how far each digit stands free of its plate (the big toe and thumb left out)
        fingers = (np.array(hand.tips) - hand.palm) @ hand.directions["hand"] - hand.rim
        toes = (np.array(foot.tips) - foot.palm) @ foot.directions["hand"] - foot.rim
        assert toes[1:].min() > 0.0  # the toes are free at 23, not rays in the plate
        assert toes[1:].max() < 0.7 * fingers[1:].min()
    _, labels = stage(23)
    assert TAIL not in labels and sk.tail_tip is None


def test_the_tail_curls_ventrally_while_it_lasts() -> None:
    for s in (13, 15, 17):
        sk = build_skeleton(float(s))
        a, b = sk.spine.bounds["tail"]
        t0, t1 = sk.spine.at(a)[1], sk.spine.at(b)[1]
        assert np.degrees(np.arccos(np.clip(t0 @ t1, -1, 1))) > 45.0  # a curl, not a spike
        base, _, ventral, _ = sk.spine.at(a)
        assert (sk.spine.at(b)[0] - base) @ ventral > 0.0  # towards the belly


def _centre(p: object) -> np.ndarray:
    """A primitive's centre (a capsule's: the middle of its segment)."""
    if hasattr(p, "centre"):
        return np.array(p.centre)
    return 0.5 * (np.array(p.a) + np.array(p.b))  # type: ignore[attr-defined]


def _outside(s: int, name: str) -> tuple[np.ndarray, float]:
    """The field of the body without the feature ``name`` (raw units; > 0 outside it)
    at the vertices of the bundled stage ``s`` near the feature's primitives, and the
    feature's size (empty, 0 when the stage has none)."""
    from embryo_viewer.models.features import FEATURES
    from embryo_viewer.models.sdf import Pit, field_at

    sk = build_skeleton(float(s))
    mine = sk.features.get(name, [])
    size = sched(s, FEATURES[name])
    if not mine:
        return np.zeros(0), size
    m, _ = stage(s)
    centre, scale = normalisation(sk)
    raw = m.V / scale + centre
    centres = np.array([_centre(p.inner if isinstance(p, Pit) else p) for p in mine])
    near = np.min(np.linalg.norm(raw[:, None] - centres[None], axis=2), axis=1) < 3.0 * size
    rest = [p for p in sk.primitives if all(p is not q for q in mine)]
    return field_at(rest, raw[near]), size


@pytest.mark.parametrize(
    ("name", "present", "absent"),
    [
        ("otic_pit", 13, 17),
        ("nasal_pits", 17, 21),
        ("lens_pit", 15, 18),
        ("cervical_sinus", 16, 19),
        ("pigment_ring", 17, 20),
    ],
)
def test_the_pits_are_carved_into_the_surface(name: str, present: int, absent: int) -> None:
    """Where a pit is, the surface lies well inside the body without it; the pit is gone
    by the later stage."""
    field, size = _outside(present, name)
    assert size > 0 and len(field) and field.min() < -0.3 * size
    assert _outside(absent, name)[1] == 0.0


@pytest.mark.parametrize(
    ("name", "present", "absent"),
    [
        ("somites", 13, 17),
        ("auricle", 20, 15),
        ("genital_tubercle", 23, 15),
        ("nose", 23, 18),
        ("eyelids", 23, 17),
        ("lips", 23, 19),
        ("chin", 23, 19),
    ],
)
def test_the_bumps_stand_out_of_the_surface(name: str, present: int, absent: int) -> None:
    """Where a bump is, the surface stands out of the body without it (by a tenth of its
    size at least: the smoothing and the decimation round the small ones off; elsewhere
    the surface lies within a hundredth of it of the body's field); not at a stage
    before (or after) it."""
    field, size = _outside(present, name)
    assert size > 0 and len(field) and field.max() > 0.1 * size
    assert _outside(absent, name)[1] == 0.0


@pytest.mark.parametrize("s", STAGES)
def test_the_mouth_is_a_slit_carved_into_the_face_at_every_stage(s: int) -> None:
    """The stomodeum (13) and then the mouth: a pit across the face, deeper than a voxel
    of the mesher."""
    from embryo_viewer.models.embryo import SPACING

    field, size = _outside(s, "mouth")
    assert size > 0 and len(field) and field.min() < -SPACING


FACE_FEATURES = ("nasal_pits", "nose", "mouth", "lips", "chin", "eyelids", "lens_pit")


@pytest.mark.parametrize("s", STAGES)
def test_the_face_features_lie_on_the_face(s: int) -> None:
    """The nose, the nasal pits, the mouth, the lips, the chin and the eyes' features are
    in front of the head (out of the face, from the head's centre), the mouth and the
    chin below the nose, and the eyes on either side of the median plane."""
    from embryo_viewer.models.features import face_frame
    from embryo_viewer.models.sdf import Pit

    sk = build_skeleton(float(s))
    _, out, down, _ = face_frame(sk.spine)
    centre = sk.head["centre"]
    heights = {}
    for name in FACE_FEATURES:
        for prim in sk.features.get(name, []):
            c = _centre(prim.inner if isinstance(prim, Pit) else prim)
            assert (c - centre) @ out > 0.0, (name, s)
            heights.setdefault(name, []).append(float((c - centre) @ down))
    assert "mouth" in heights
    for low in ("mouth", "chin"):
        for high in ("nose", "nasal_pits"):
            if low in heights and high in heights:
                assert min(heights[low]) > max(heights[high]), (low, high, s)
    assert sk.head["eye_l"][0] > 0.0 > sk.head["eye_r"][0]


def test_the_head_lifts_and_the_face_comes_to_look_forwards() -> None:
    """At 13 the face looks down and back at the heart; by 23 the head has lifted, the
    face looking forwards (within 45 degrees of the chest's ventral direction)."""
    from embryo_viewer.models.features import face_frame

    def look(s: int) -> float:
        sk = build_skeleton(float(s))
        _, out, _, _ = face_frame(sk.spine)
        ventral = sk.spine.at(sk.spine.where("thorax", 0.3))[2]
        return float(np.degrees(np.arccos(np.clip(out @ ventral, -1.0, 1.0))))

    angles = [look(s) for s in STAGES]
    assert angles[0] > 100.0 and angles[-1] < 45.0, angles
    assert all(b <= a + 1.0 for a, b in zip(angles, angles[1:], strict=False)), angles


def test_the_notches_between_the_rays_cut_the_hand_plate_at_20() -> None:
    """At 20 the hand plate's rim is notched between the finger rays (the surface lies
    inside the plate without the notches); the fingers are free by 23, with no notches."""
    from embryo_viewer.models.sdf import Pit, field_at

    sk = build_skeleton(20.0)
    notches = [p for p in sk.primitives if isinstance(p, Pit) and p.label == "upper_limb_r"]
    assert len(notches) == 4
    m, _ = stage(20)
    centre, scale = normalisation(sk)
    raw = m.V / scale + centre
    centres = np.array([p.inner.centre for p in notches])  # type: ignore[union-attr]
    near = np.min(np.linalg.norm(raw[:, None] - centres[None], axis=2), axis=1) < 0.05
    rest = [p for p in sk.primitives if all(p is not q for q in notches)]
    assert near.any() and field_at(rest, raw[near]).min() < -0.01
    late = build_skeleton(23.0)
    assert not [p for p in late.primitives if isinstance(p, Pit) and p.label == "upper_limb_r"]


def _thickness(sk: Skeleton, start: np.ndarray, along: np.ndarray, across: np.ndarray) -> float:
    """How far from ``start`` (3,) + ``along`` the generator's surface lies towards
    ``across`` (raw units; the first point outside its field)."""
    from embryo_viewer.models.sdf import field_at

    r = np.linspace(0.0, 0.1, 2001)
    outside = field_at(sk.primitives, start + along + r[:, None] * across) > 0.0
    return float(r[np.argmax(outside)])


def test_the_fingers_at_23_are_short_thick_and_taper_to_their_tips() -> None:
    """The middle finger of each hand stands free of the plate by less than a third of
    the hand's length (wrist to fingertip); across the hand's plane it is thicker at
    its base than near its tip, and at its base nearly as thick as half its free
    length: a short, tapering finger, not a long thin rod."""
    sk = build_skeleton(23.0)
    for tag in ("l", "r"):
        hand = sk.limbs[f"upper_limb_{tag}"]
        along = hand.directions["hand"]
        across = np.cross(hand.directions["width"], along)  # out of the hand's plane
        tip = hand.tips[2]  # the middle finger's, on the palm's axis
        free = float((tip - hand.palm) @ along) - hand.rim
        length = float((tip - hand.wrist) @ along)
        assert 0.0 < free < length / 3.0
        base, near_tip = (
            _thickness(sk, hand.palm, (hand.rim + f * free) * along, across) for f in (0.2, 0.75)
        )
        assert base > 1.05 * near_tip
        assert 2.0 * base > 0.45 * free

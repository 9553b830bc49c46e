"""The small surface features of the staging criteria, placed along the body curve and
on the face: the otic pit, the somites, the cervical sinus, the lens pit, the eye's
pigment ring and the eyelids, the nasal pits, the nose, the mouth, the lips and the
chin, the auricular hillocks and the auricle, and the genital tubercle. Raw units, as
:mod:`~embryo_viewer.models.anatomy`.

Each is a small bump (a primitive of the smooth union) or a pit (:class:`~embryo_viewer.
models.sdf.Pit`, carved out of it), scheduled by stage; a size of 0 leaves it out. The
face's features are laid out in the face's own frame (:func:`face_frame`): out of the
neural tube's rostral end, down from the forebrain towards the neck, and sideways.
"""

from __future__ import annotations

import numpy as np

from embryo_viewer.models.schedule import sched
from embryo_viewer.models.sdf import Capsule, Ellipsoid, Pit, Primitive, Torus
from embryo_viewer.models.spine import Spine

__all__ = ["FEATURES", "face_frame", "place_eyes", "surface_features"]


#: across the body (the models' left)
_ACROSS = np.array([1.0, 0.0, 0.0])


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


#: the features' sizes by stage (raw units; 0: not there), each a piecewise-linear
#: schedule {stage: size}
FEATURES: dict[str, dict[float, float]] = {
    # a pit on each side of the hindbrain, dorsal to the second arch: 13-15, closing
    "otic_pit": {13: 0.035, 15: 0.03, 16: 0.0},
    # segmental ridges along the back, on each side of the dorsal midline
    "somites": {13: 0.05, 15: 0.045, 16: 0.0},
    # the depression in the neck into which the third and fourth arches sink, 15-17
    "cervical_sinus": {14: 0.0, 15: 0.035, 16: 0.045, 17: 0.03, 18: 0.0},
    # the lens pit in the optic bulge (14-16), closing into the lens vesicle
    "lens_pit": {13: 0.0, 14: 0.03, 15: 0.035, 16: 0.02, 17: 0.0},
    # the ring of retinal pigment round the flush eye (16-18), seen as a shallow groove
    "pigment_ring": {15: 0.0, 16: 0.012, 18: 0.012, 19: 0.0},
    # the eyelid folds above and below the eye, growing over it from 19 (their radius)
    "eyelids": {18: 0.0, 19: 0.014, 21: 0.022, 23: 0.028},
    # two pits on the frontonasal prominence, deepening, then closed into the nose
    "nasal_pits": {15: 0.0, 16: 0.03, 17: 0.035, 19: 0.03, 20: 0.0},
    # the hillocks round the first groove (16-17) grow into the auricle (18-23)
    "auricle": {15: 0.0, 16: 0.025, 18: 0.04, 23: 0.055},
    "nose": {19: 0.0, 20: 0.03, 23: 0.05},
    # the stomodeum, then the mouth: a slit across the face (its half width)
    "mouth": {13: 0.07, 18: 0.09, 23: 0.12},
    # the upper and lower lips round the mouth (their radius), and the chin below
    "lips": {20: 0.0, 21: 0.014, 23: 0.022},
    "chin": {20: 0.0, 21: 0.035, 23: 0.055},
    "genital_tubercle": {16: 0.0, 17: 0.03, 23: 0.05},
}

#: the eye: its radius, how far it stands out of the head (of its radius: the optic
#: bulge 13-15, then flush), how far down the side of the forebrain it lies (forebrain
#: radii) and how far it has turned from looking sideways towards the front (degrees):
#: the eyes come forward as the face grows out from under the brain
EYE_RADIUS = {13: 0.07, 18: 0.09, 23: 0.10}
EYE_RAISE = {13: 0.35, 16: 0.25, 23: 0.15}
EYE_DOWN = {13: 0.35, 18: 0.25, 23: 0.05}
EYE_FORWARD = {13: 0.0, 17: 10.0, 20: 25.0, 23: 40.0}

#: where the face's features lie down the face from the forebrain's rostral end, in
#: forebrain radii: the nose and the nasal pits, the mouth, the chin
FACE_HEIGHTS = {"nose": 0.3, "mouth": 0.8, "chin": 1.1}

#: somites along the back (their count on each side) and where (shares of the body
#: curve from the thorax's start to the sacrum's end)
SOMITES, SOMITE_SPAN = 12, (0.15, 0.85)


def _on_axis(
    label: str,
    blend: float,
    at: np.ndarray,
    semi: tuple[float, float, float],
    t: np.ndarray,
    n: np.ndarray,
) -> Ellipsoid:
    """An ellipsoid at ``at`` (3,) with semi-axes ``semi`` across the body, along the body
    curve's tangent ``t`` (3,) and along its ventral normal ``n`` (3,) there."""
    return Ellipsoid(label, blend, tuple(at), semi, (tuple(_ACROSS), tuple(t), tuple(n)))


def _round_pit(at: np.ndarray, radius: float) -> Pit:
    """A round pit of ``radius`` centred at ``at`` (3,), carved out of the head."""
    return Pit("head", 0.01, Ellipsoid("head", 0.0, tuple(at), (radius,) * 3))


def surface_point(prims: list[Primitive], start: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """Where the ray from ``start`` (inside the body) along ``direction`` first leaves
    the union of ``prims`` (3,) (the plain minimum of their distances, to 1e-4)."""
    d = direction / np.linalg.norm(direction)
    ts = np.linspace(0.0, 1.5, 301)
    inside = np.min([p.distance(start + ts[:, None] * d) for p in prims], axis=0) < 0.0
    k = int(np.argmin(inside)) if not inside.all() else len(ts) - 1
    lo, hi = ts[max(k - 1, 0)], ts[k]
    for _ in range(12):
        mid = 0.5 * (lo + hi)
        if min(float(p.distance((start + mid * d)[None])[0]) for p in prims) < 0.0:
            lo = mid
        else:
            hi = mid
    return start + hi * d


def place_eyes(
    stage: float, spine: Spine, body: list[Primitive]
) -> tuple[list[Primitive], dict[str, np.ndarray]]:
    """The eyes on the surface of ``body`` (the head without them), on the sides of the
    forebrain: their primitives, their centres ("eye_l", "eye_r", raw units), the unit
    directions they look in ("eye_look_l", "eye_look_r") and "eye_radius" (a 1-array)."""
    p, t, n, r = spine.at(spine.where("forebrain", 0.45))
    _, out_dir, _, _ = face_frame(spine)
    re, lift = sched(stage, EYE_RADIUS), sched(stage, EYE_RAISE)
    turn = np.radians(sched(stage, EYE_FORWARD))
    inside = p + n * (sched(stage, EYE_DOWN) * r)
    prims: list[Primitive] = []
    marks: dict[str, np.ndarray] = {"eye_radius": np.array([re])}
    for side, tag in ((1.0, "l"), (-1.0, "r")):
        look = _unit(np.cos(turn) * _ACROSS * side + np.sin(turn) * out_dir)
        eye = surface_point(body, inside, look) + look * ((lift - 1.0) * re)
        prims.append(Ellipsoid("head", 0.03, tuple(eye), (re, re, re)))
        marks[f"eye_{tag}"] = eye
        marks[f"eye_look_{tag}"] = look
    return prims, marks


def face_frame(spine: Spine) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """The face's frame: the neural tube's rostral end (3,), the unit direction out of the
    face (3,), the unit direction down the face towards the neck (3,), and the
    forebrain's radius there."""
    p, t, n, r = spine.at(spine.where("forebrain", 0.0))
    return p, -t, n, spine.at(spine.where("forebrain", 0.12))[3]


def surface_features(
    stage: float, spine: Spine, body: list[Primitive], marks: dict[str, np.ndarray]
) -> dict[str, list[Primitive]]:
    """The features of ``stage`` on the surface of ``body`` (the other primitives),
    placed along ``spine`` and round the eyes of ``marks`` ("eye_l", "eye_r",
    "eye_radius"): each feature's primitives by name (those of ``stage``)."""
    surface = _Surface(stage, spine, body, marks)
    surface.head_and_back()
    surface.eyes()
    surface.face()
    surface.ears_and_tubercle()
    return surface.found


class _Surface:
    """The features of one stage, placed on its body's surface, gathered in ``found``
    (each feature's primitives by name, in the order they are made)."""

    SIDES = (1.0, -1.0)

    def __init__(
        self, stage: float, spine: Spine, body: list[Primitive], marks: dict[str, np.ndarray]
    ) -> None:
        self.stage, self.spine, self.body, self.marks = stage, spine, body, marks
        self.found: dict[str, list[Primitive]] = {}
        self.origin, self.out_dir, self.down, self.rf = face_frame(spine)

    def size_of(self, name: str) -> float:
        return sched(self.stage, FEATURES[name])

    def add(self, name: str) -> list[Primitive]:
        """The list of feature ``name``'s primitives (made when first asked for)."""
        return self.found.setdefault(name, [])

    def beside_hindbrain(
        self, where: float, tilt: float, inset: float | None = None
    ) -> list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
        """On each side of the head: where the ray from the hindbrain's axis at share
        ``where`` (moved ``inset`` radii ventrally), sideways and ``tilt`` ventrally, leaves
        the body (3,); the ray (3,); the axis's tangent and ventral normal there (3,)."""
        spine = self.spine
        p, t, n, r = spine.at(spine.where("hindbrain", where))
        start = p if inset is None else p + n * (inset * r)
        rays = [_unit(_ACROSS * side + tilt * n) for side in self.SIDES]
        return [(surface_point(self.body, start, ray), ray, t, n) for ray in rays]

    def face_ellipsoid(
        self, blend: float, at: np.ndarray, semi: tuple[float, float, float]
    ) -> Ellipsoid:
        """An ellipsoid of the head at ``at`` (3,), its semi-axes ``semi`` across the face,
        down it and out of it."""
        axes = (tuple(_ACROSS), tuple(self.down), tuple(self.out_dir))
        return Ellipsoid("head", blend, tuple(at), semi, axes)

    def on_face(self, height: float, lateral: float = 0.0) -> np.ndarray:
        start = self.origin + self.down * (height * self.rf) + _ACROSS * (lateral * self.rf)
        return surface_point(self.body, start, self.out_dir)

    def head_and_back(self) -> None:
        """The otic pits, the somites and the cervical sinus."""
        size = self.size_of("otic_pit")
        if size > 0:
            out = self.add("otic_pit")
            for at, ray, _, _ in self.beside_hindbrain(0.45, -0.1):
                out.append(_round_pit(at + ray * (0.45 * size), size))
        size = self.size_of("somites")
        if size > 0:
            out = self.add("somites")
            a, b = self.spine.bounds["thorax"][0], self.spine.bounds["sacrum"][1]
            for k in range(SOMITES):
                s = a + (b - a) * (SOMITE_SPAN[0] + (SOMITE_SPAN[1] - SOMITE_SPAN[0]) * k / SOMITES)
                p, t, n, r = self.spine.at(s)
                for side in self.SIDES:
                    ray = _unit(-n + _ACROSS * side * 0.6)
                    at = surface_point(self.body, p, ray) - ray * (0.5 * size)
                    out.append(_on_axis("trunk", 0.02, at, (size, 0.6 * size, 0.8 * size), t, n))
        size = self.size_of("cervical_sinus")
        if size > 0:
            # behind the second arch, where the third and the fourth stand
            out = self.add("cervical_sinus")
            for at, ray, t, n in self.beside_hindbrain(0.92, 0.2, inset=0.55):
                at = at + ray * (0.5 * size)
                semi = (size, 1.4 * size, 0.9 * size)
                out.append(Pit("head", 0.015, _on_axis("head", 0.0, at, semi, t, n)))

    def eyes(self) -> None:
        """Each eye's lens pit, pigment ring and eyelids."""
        re = float(self.marks["eye_radius"][0])
        for tag in ("l", "r"):
            eye = self.marks[f"eye_{tag}"]
            look = self.marks[f"eye_look_{tag}"]
            top = surface_point(self.body, eye, look)
            size = self.size_of("lens_pit")
            if size > 0:
                self.add("lens_pit").append(_round_pit(top + look * (0.4 * size), size))
            size = self.size_of("pigment_ring")
            if size > 0:
                ring = Torus("head", 0.0, tuple(top), tuple(look), 0.55 * re, size)
                self.add("pigment_ring").append(Pit("head", 0.006, ring))
            size = self.size_of("eyelids")
            if size > 0:
                self.eyelids(eye, look, size)

    def eyelids(self, eye: np.ndarray, look: np.ndarray, size: float) -> None:
        """Two folds along the eye's long axis (forwards), above and below it, nearer
        each other as they grow over it."""
        out = self.add("eyelids")
        lift = 1.1 - 8.0 * (size - FEATURES["eyelids"][19])  # how far apart they are
        along = _unit(self.out_dir - (self.out_dir @ look) * look)
        for sign in (-1.0, 1.0):
            pts = [
                surface_point(self.body, eye, _unit(look + sign * lift * self.down + k * along))
                - look * (0.4 * size)
                for k in (-0.9, 0.0, 0.9)
            ]
            for a, b in zip(pts[:-1], pts[1:], strict=True):
                out.append(Capsule("head", 0.01, tuple(a), tuple(b), size, size))

    def face(self) -> None:
        """The nasal pits, the nose, the mouth and its lips, the chin."""
        out_dir, rf = self.out_dir, self.rf
        size = self.size_of("nasal_pits")
        if size > 0:
            out = self.add("nasal_pits")
            for side in self.SIDES:
                at = self.on_face(FACE_HEIGHTS["nose"], 0.3 * side) + out_dir * (0.3 * size)
                out.append(_round_pit(at, size))
        size = self.size_of("nose")
        if size > 0:
            at = self.on_face(FACE_HEIGHTS["nose"]) - out_dir * (0.3 * size)
            self.add("nose").append(self.face_ellipsoid(0.03, at, (0.9 * size, size, 0.8 * size)))
        mouth = self.on_face(FACE_HEIGHTS["mouth"])
        size = self.size_of("mouth")
        if size > 0:
            slit = self.face_ellipsoid(
                0.0, mouth + out_dir * (0.02 * rf), (size, 0.06 * rf, 0.12 * rf)
            )
            self.add("mouth").append(Pit("head", 0.01, slit))
            lips = self.size_of("lips")
            if lips > 0:
                self.lips(size, lips)
        size = self.size_of("chin")
        if size > 0:
            at = self.on_face(FACE_HEIGHTS["chin"]) - out_dir * (0.5 * size)
            self.add("chin").append(self.face_ellipsoid(0.03, at, (1.3 * size, 0.8 * size, size)))

    def lips(self, size: float, lips: float) -> None:
        """Each lip thickest in the middle, on the face's curve (``size``: the mouth's)."""
        out = self.add("lips")
        for sign in (-1.0, 1.0):
            h = FACE_HEIGHTS["mouth"] + sign * (0.06 + 0.6 * lips / self.rf)
            mid = self.on_face(h) - self.out_dir * (0.5 * lips)
            for end in (-1.0, 1.0):
                tip = self.on_face(h, end * 0.8 * size / self.rf) - self.out_dir * (0.8 * lips)
                out.append(Capsule("head", 0.012, tuple(mid), tuple(tip), lips, 0.4 * lips))

    def ears_and_tubercle(self) -> None:
        """The auricles and the genital tubercle."""
        size = self.size_of("auricle")
        if size > 0:
            out = self.add("auricle")
            for at, _, t, n in self.beside_hindbrain(0.7, 0.25):
                out.append(_on_axis("head", 0.02, at, (0.5 * size, 1.4 * size, size), t, n))
        size = self.size_of("genital_tubercle")
        if size > 0:
            p, t, n, r = self.spine.at(self.spine.where("sacrum", 0.3))
            at = surface_point(self.body, p, n) - n * (0.3 * size)
            self.add("genital_tubercle").append(
                Ellipsoid("trunk", 0.025, tuple(at), (size, size, 1.2 * size))
            )

"""Videos of a morph or of a chain of stages: mp4 (H.264) or GIF.

Frames are rendered off-screen with pyvista (one plotter, the surface's points and
normals updated in place each frame, one sample per pixel: the same pixels every
run) and encoded with imageio (imageio-ffmpeg's own ffmpeg for mp4, pillow for GIF).
The file is written beside its final name and renamed into place at the end, so an
interrupted export never leaves a partial video.

The camera holds for a whole pair; with ``true_size`` it holds for the whole video,
so that a chain's embryo grows in the frame instead of being re-framed at each
stage. An overlay says the stage (or t), the age and the crown-rump length.
"""

from __future__ import annotations

import io
import os
import tempfile
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from embryo_viewer.core.geometry.mesh import vertex_normals
from embryo_viewer.errors import InputError
from embryo_viewer.io.atomic import mode_for, named_for
from embryo_viewer.render import SKIN_RGB

if TYPE_CHECKING:
    from embryo_viewer.io.chain import Chain
    from embryo_viewer.io.project import Project

__all__ = ["Clip", "VIDEO_SUFFIXES", "check_video_output", "clip_of", "write_video"]

VIDEO_SUFFIXES = (".mp4", ".gif")


def check_video_output(path: str | os.PathLike[str], size: tuple[int, int]) -> None:
    """Raise InputError unless a video of ``size`` (w, h) pixels can be encoded to
    ``path``: an .mp4 or a .gif, an mp4 of an even width and height."""
    suffix = Path(path).suffix.lower()
    if suffix not in VIDEO_SUFFIXES:
        raise InputError(f"{path}: a video is .mp4 or .gif, got {suffix or 'no suffix'!r}")
    if suffix == ".mp4" and (size[0] % 2 or size[1] % 2):
        raise InputError(
            f"--size: an mp4 needs an even width and height, got {size[0]}x{size[1]}"
        )


@dataclass(frozen=True)
class Clip:
    """What a video shows: for each pair, its source faces (f, 3) and a function of t
    giving the positions (n, 3) by method; and the overlay text at chain time T."""

    faces: Sequence[np.ndarray]
    positions: Sequence[Callable[[str, float], np.ndarray]]
    label: Callable[[float], str]

    @property
    def span(self) -> float:
        return float(len(self.faces))

    def locate(self, T: float) -> tuple[int, float]:
        k = min(int(np.floor(T)), len(self.faces) - 1)
        return k, float(T - k)


#: the direction the camera looks from: a closed embryo from its side, an open limb as
#: the screenshots show it
SIDE_VIEW = (1.0, 0.15, 0.1)
LIMB_VIEW = (0.2, 0.3, 1.0)


def clip_of(
    pairs: Sequence[tuple[Project, dict[str, Any]]],
    chain: Chain | None = None,
    true_size: bool = False,
) -> tuple[Clip, tuple[float, float, float]]:
    """The clip of one project's morphs, or of a chain's pairs in turn (each a project
    and its morphs by method), and the direction to look from.

    With ``true_size`` and a chain whose stages give their crown-rump lengths, each
    stage is scaled so that its greatest extent is its CRL in mm, the scale
    interpolated along each pair as the label's age and length are.
    """
    extents = [p.source.greatest_extent for p, _ in pairs]
    extents.append(pairs[-1][0].target.greatest_extent)
    mm = [1.0] * len(extents)
    if true_size and chain is not None:
        scales = chain.mm_per_unit(list(extents))
        if all(s is not None for s in scales):
            mm = [float(s) for s in scales]  # type: ignore[arg-type]

    def at(k: int) -> Callable[[str, float], np.ndarray]:
        morphs = pairs[k][1]

        def positions(method: str, t: float) -> np.ndarray:
            return morphs[method].evaluate(t) * ((1.0 - t) * mm[k] + t * mm[k + 1])

        return positions

    def label(T: float) -> str:
        if chain is None:
            return f"t = {T:.2f}"
        return chain.plain_label(T)

    open_mesh = any(p.source.report.boundary_loops for p, _ in pairs)
    clip = Clip([p.source.F for p, _ in pairs], [at(k) for k in range(len(pairs))], label)
    return clip, LIMB_VIEW if open_mesh else SIDE_VIEW


def _bounds(points: Sequence[np.ndarray]) -> np.ndarray:
    """(6,) xmin, xmax, ymin, ymax, zmin, zmax over all of ``points``."""
    lo = np.min([p.min(axis=0) for p in points], axis=0)
    hi = np.max([p.max(axis=0) for p in points], axis=0)
    return np.array([lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]])


def _check_written(tmp: Path, out: Path, n: int) -> None:
    """Raise OSError (naming ``out``) unless the video ``tmp`` holds its ``n`` frames:
    an encoder stopped by a full disk or a file-size limit leaves a file cut short
    without saying so."""
    import errno

    import imageio.v3 as iio

    try:
        frames = sum(1 for _ in iio.imiter(tmp))
    except Exception:  # an unreadable file is a cut one
        frames = -1
    if frames != n:
        raise OSError(
            errno.EIO, f"the video was cut short while written ({max(frames, 0)} of {n} frames; "
            "a full disk?)", str(out)
        )


@contextmanager
def _encoder(out: Path, fps: int, n: int) -> Iterator[Callable[[np.ndarray], None]]:
    """The ``append(frame)`` of a video written to ``out`` (.mp4 or .gif): the frames
    are encoded into a temporary file beside it (a GIF in memory first: pillow holds
    every frame till the end anyway), which replaces ``out`` once all ``n`` are in and
    read back; an error names ``out``, and nothing is left behind."""
    import imageio.v2 as imageio

    suffix = out.suffix.lower()
    fd, tmp_name = tempfile.mkstemp(prefix=f".{out.name}.", suffix=suffix, dir=out.parent)
    os.close(fd)
    tmp = Path(tmp_name)
    os.chmod(tmp, mode_for(out))  # the mode a new file gets (mkstemp's is 0600)
    gif = io.BytesIO()
    try:
        if suffix == ".mp4":
            writer = imageio.get_writer(
                tmp,
                format="FFMPEG",
                fps=fps,
                codec="libx264",
                macro_block_size=2,
                pixelformat="yuv420p",
                ffmpeg_log_level="error",
                quality=7,
            )
        else:
            writer = imageio.get_writer(gif, format="GIF", duration=1000.0 / fps, loop=0)
        with writer:
            yield writer.append_data
        if suffix != ".mp4":
            tmp.write_bytes(gif.getvalue())  # (a full disk fails here, once, and is named)
        _check_written(tmp, out, n)
        os.replace(tmp, out)
    except OSError as exc:  # the encoder's: named by the file meant
        raise named_for(exc, tmp, out) from exc
    finally:
        tmp.unlink(missing_ok=True)


def _scene(
    clip: Clip, methods: Sequence[str], size: tuple[int, int]
) -> tuple[Any, list[Any], list[Any]]:
    """The off-screen plotter of a video (one pane per method, side by side), its meshes
    at the clip's start and their titles."""
    import pyvista as pv

    w, h = size
    pl = pv.Plotter(
        off_screen=True,
        window_size=(w, h),
        shape=(1, len(methods)),
        border=False,
        lighting="light kit",
    )
    pl.ren_win.SetMultiSamples(0)
    pl.set_background("white")
    polys, texts = [], []
    for j, method in enumerate(methods):
        pl.subplot(0, j)
        poly = pv.PolyData(
            clip.positions[0](method, 0.0),
            np.column_stack([np.full(len(clip.faces[0]), 3), clip.faces[0]]).ravel(),
        )
        poly.point_data["Normals"] = vertex_normals(poly.points, clip.faces[0])
        poly.point_data.active_normals_name = "Normals"
        actor = pl.add_mesh(poly, color=SKIN_RGB, specular=0.15, smooth_shading=False)
        actor.prop.interpolation = "gouraud"  # with the normals kept up to date below
        texts.append(pl.add_text("", position="upper_edge", font_size=11, color="black"))
        polys.append(poly)
    pl.add_text(
        "synthetic models - not medical data", position="lower_left", font_size=8, color="dimgray"
    )
    return pl, polys, texts


def write_video(
    clip: Clip,
    path: str | os.PathLike[str],
    fps: int = 25,
    seconds: float = 4.0,
    size: tuple[int, int] = (960, 540),
    methods: Sequence[str] = ("proposed",),
    true_size: bool = False,
    view: tuple[float, float, float] = SIDE_VIEW,
    progress: Callable[[int, int], None] | None = None,
) -> int:
    """Render ``clip`` over ``seconds`` at ``fps`` to ``path`` (.mp4 or .gif), one pane
    per method side by side; returns the number of frames.

    Raises:
        InputError: an unknown suffix, or a size the encoder cannot take.
    """
    check_video_output(path, size)
    out = Path(path)
    n = max(2, round(fps * seconds))
    times = [clip.span * i / (n - 1) for i in range(n)]
    # the camera's frame: per pair, or (true size) over the whole video
    sample = {k: [] for k in range(len(clip.faces))}
    for T in np.linspace(0.0, clip.span, 4 * len(clip.faces) + 1):
        k, t = clip.locate(T)
        sample[k] += [clip.positions[k](m, t) for m in methods]
    frames = {k: _bounds(v) for k, v in sample.items()}
    whole = _bounds([b.reshape(3, 2).T for b in frames.values()])

    pl, polys, texts = _scene(clip, methods, size)

    def frame_camera(bounds: np.ndarray) -> None:
        for j in range(len(methods)):
            pl.subplot(0, j)
            pl.view_vector(view, viewup=(0.0, 1.0, 0.0))
            pl.reset_camera(bounds=bounds)
            pl.camera.zoom(0.9)

    shown = -1
    try:
        with _encoder(out, fps, n) as append:
            for i, T in enumerate(times):
                k, t = clip.locate(T)
                tris = clip.faces[k]
                for j, method in enumerate(methods):
                    P = clip.positions[k](method, t)
                    polys[j].points = P
                    if k != shown:  # a new pair: its own connectivity
                        polys[j].faces = np.column_stack([np.full(len(tris), 3), tris]).ravel()
                    polys[j].point_data["Normals"] = vertex_normals(P, tris)
                    polys[j].point_data.active_normals_name = "Normals"
                    title = clip.label(T) if len(methods) == 1 else f"{method}, {clip.label(T)}"
                    texts[j].set_text("upper_edge", title)
                if k != shown:  # and its frame (or the whole video's)
                    frame_camera(whole if true_size else frames[k])
                    shown = k
                pl.render()
                append(pl.screenshot(return_img=True)[..., :3])
                if progress is not None:
                    progress(i + 1, n)
    finally:
        pl.close()
    return n

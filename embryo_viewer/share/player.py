"""The one-file offline web player: an exported ``.glb`` inside a self-contained HTML page.

The page (``web/page.html``) holds the glTF binary as base64 and the player's script
(``web/player.js``: ``web/player/main.js`` of the repository bundled with three.js by
``make web-player``; three.js's licence travels in the page). Nothing is fetched: it opens
from ``file://`` with no network, and plays the file's animation with a t slider (a
stage slider for a chain), play/pause/loop, the caption of the app's timeline, landmark
labels, a method switch when two methods were exported, and keyboard control.
"""

from __future__ import annotations

import base64
import html
import json
from importlib import resources
from typing import Any

__all__ = ["player_html"]


def _asset(name: str) -> str:
    return (resources.files("embryo_viewer.share") / "web" / name).read_text(encoding="utf-8")


def _alt(extras: dict[str, Any]) -> str:
    """What the view shows, for a screen reader."""
    stages = extras.get("stages") or []
    methods = " and ".join(extras.get("methods", []))
    if stages:
        what = (
            f"3D morph of the embryo from Carnegie stage {stages[0]['stage']} to "
            f"{stages[-1]['stage']}"
        )
    else:
        what = f"3D morph of {extras.get('title', 'a project')} from source to target"
    return f"{what} ({methods}); the slider below sets the time"


def player_html(glb: bytes, extras: dict[str, Any]) -> bytes:
    """The page (UTF-8) that plays ``glb``; ``extras`` the file's player information
    (:meth:`~embryo_viewer.share.export.Export.extras`), for the title and alt text."""
    bundle = _asset("player.js")
    versions = json.loads(_asset("bundle.json"))
    licence = _asset("three-LICENSE.txt").replace("--", "- -")
    stages = extras.get("stages") or []
    slider = "Carnegie stage" if stages else "Time t from source to target"
    page = _asset("page.html")
    fill = {
        "@TITLE@": html.escape(f"{extras.get('title', 'morph')} — embryo-viewer"),
        "@ALT@": html.escape(_alt(extras)),
        "@SLIDER@": html.escape(slider),
        "@THREE@": f"three.js {versions['three']}, MIT licence",
        "@LICENCE@": licence,
        "@MODEL@": base64.b64encode(glb).decode("ascii"),
    }
    for key, value in fill.items():
        page = page.replace(key, value)
    if "</script" in bundle.lower():
        raise RuntimeError("the bundled player holds '</script' and cannot be inlined")
    return page.replace("@PLAYER@", bundle).encode("utf-8")

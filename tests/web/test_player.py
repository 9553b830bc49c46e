"""The one-file web player in a real browser (headless Chromium, no network): it draws
W(t) where the app draws it, scrubs a chain to its last stage, switches methods and
answers the keyboard, with nothing fetched and no console error."""

from __future__ import annotations

import base64
import os
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.cli import main
from embryo_viewer.io.morph_cache import read_cache
from embryo_viewer.io.project import load_project
from tests.resources import CHAIN, DEMO, SERIES
from tests.web.browser import (
    canvas_image,
    drawn,
    errors,
    fetched,
    have_browser,
    open_page,
    slide_to,
    start_browser,
)

#: the silhouettes of the page's and the app's W(t) agree at least this much
IOU = 0.95


@pytest.fixture(scope="module")
def browser():  # type: ignore[no-untyped-def]
    have_browser()
    driver = start_browser()
    yield driver
    driver.quit()


def _export(folder: Path, source: Path, name: str, *extra: str) -> Path:
    out = folder / name
    assert main(["export", str(source), "-o", str(out), *extra]) == 0
    return out


def _glb(page: Path):  # type: ignore[no-untyped-def]
    """The glTF inside an exported page."""
    import pygltflib

    text = page.read_text(encoding="utf-8")
    found = re.search(r'<script type="application/octet-stream;base64" id="model">([^<]*)<', text)
    assert found, "the page holds no model"
    return pygltflib.GLTF2.load_from_bytes(base64.b64decode(found.group(1)))


def _app_render(P: np.ndarray, F: np.ndarray, doc, size: tuple[int, int]) -> np.ndarray:  # type: ignore[no-untyped-def]
    """(h, w, 3) the app's VTK render of the mesh (P, F) from the file's camera."""
    import pyvista as pv

    node = next(n for n in doc.nodes if n.camera is not None)
    camera = doc.cameras[node.camera].perspective
    faces = np.hstack([np.full((len(F), 1), 3), F]).ravel()
    pl = pv.Plotter(off_screen=True, window_size=list(size))
    try:
        pl.background_color = "white"
        pl.add_mesh(pv.PolyData(P, faces), color="tan", smooth_shading=True)
        pl.camera.position = node.translation
        pl.camera.focal_point = node.extras["target"]
        pl.camera.up = node.extras["up"]
        pl.camera.view_angle = float(np.degrees(camera.yfov))
        pl.camera.clipping_range = (camera.znear, camera.zfar)
        return np.asarray(pl.screenshot(return_img=True))[..., :3]
    finally:
        pl.close()


def _silhouette_iou(page_img: np.ndarray, app_img: np.ndarray) -> float:
    a = page_img.min(axis=2) < 235
    b = app_img.min(axis=2) < 235
    assert a.shape == b.shape and a.sum() > 500 and b.sum() > 500
    iou = float((a & b).sum() / (a | b).sum())
    print(f"silhouette IoU {iou:.4f}")
    return iou


def _check_clean(driver) -> None:  # type: ignore[no-untyped-def]
    assert fetched(driver) == []
    assert errors(driver) == []


def test_the_pair_page_draws_w_at_half_where_the_app_does_and_answers_the_keys(
    browser,
    tmp_path: Path,  # type: ignore[no-untyped-def]
) -> None:
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    for f in DEMO.parent.iterdir():
        shutil.copy(f, tmp_path / f.name)
    project = tmp_path / DEMO.name
    page = _export(tmp_path, project, "limb.html")
    open_page(browser, page)
    browser.find_element(By.ID, "labels").click()  # the silhouette without labels
    slide_to(browser, 0.5)
    assert browser.execute_script("return player.T") == 0.5
    assert browser.execute_script("return player.caption()") == "t = 0.50"
    shot = canvas_image(browser)
    morph = read_cache(load_project(project))[0]["proposed"]
    F = load_project(project).source.F
    app = _app_render(morph.evaluate(0.5), F, _glb(page), (shot.shape[1], shot.shape[0]))
    assert _silhouette_iou(shot, app) >= IOU
    assert _silhouette_iou(
        shot, _app_render(morph.evaluate(0.0), F, _glb(page), (shot.shape[1], shot.shape[0]))
    ) < _silhouette_iou(shot, app)
    body = browser.find_element(By.TAG_NAME, "body")
    body.send_keys(Keys.ARROW_RIGHT)
    assert browser.execute_script("return player.T") == pytest.approx(0.52)
    body.send_keys(Keys.END)
    assert browser.execute_script("return player.T") == 1.0
    body.send_keys(Keys.SPACE)  # at the end, play starts again from 0
    assert browser.execute_script("return player.playing") is True
    drawn(browser)
    body.send_keys(Keys.SPACE)
    assert browser.execute_script("return player.playing") is False
    assert 0.0 <= browser.execute_script("return player.T") < 1.0
    view = browser.find_element(By.ID, "view")
    assert "3D morph of limb" in view.get_attribute("aria-label")
    assert browser.find_element(By.ID, "notice").text == "synthetic models — not medical data"
    _check_clean(browser)


def test_the_chain_page_scrubs_13_to_23_offline(browser, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    page = _export(tmp_path, CHAIN, "chain.html")
    open_page(browser, page)
    assert browser.execute_script("return player.span") == 10
    slide_to(browser, 4.5)  # stage 17 -> 18 at t = 0.5
    assert browser.execute_script("return player.visible()") == ["stage17_18:proposed"]
    assert browser.execute_script("return player.caption()").startswith(
        "Carnegie stage 17 → 18 (t = 0.50)"
    )
    from selenium.webdriver.common.by import By

    browser.find_element(By.ID, "labels").click()
    shot = canvas_image(browser)
    pair = load_project(SERIES / "stage17_18.evp.json")
    morph = read_cache(pair)[0]["proposed"]
    app = _app_render(
        morph.evaluate(0.5), pair.source.F, _glb(page), (shot.shape[1], shot.shape[0])
    )
    assert _silhouette_iou(shot, app) >= IOU
    browser.find_element(By.ID, "labels").click()
    slide_to(browser, 10)
    assert browser.execute_script("return player.visible()") == ["stage22_23:proposed"]
    assert browser.execute_script("return player.caption()").startswith("Carnegie stage 23")
    _check_clean(browser)
    shots = os.environ.get("EMBRYO_VIEWER_DOC_SHOTS")  # `make docs-figures` keeps the picture
    slide_to(browser, 6.4)
    # the labels follow the surface: those of the far (right) side are drawn faint
    faint = browser.execute_script(
        "return [...document.querySelectorAll('.landmark.behind')].map((e) => e.textContent)"
    )
    assert faint and all(name.startswith("r_") for name in faint), faint
    picture = tmp_path / "web-player.png"
    browser.save_screenshot(str(picture))
    if shots:
        shutil.copy(picture, Path(shots) / "web-player.png")


def test_the_compare_page_switches_between_the_methods(browser, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select

    for f in DEMO.parent.iterdir():
        shutil.copy(f, tmp_path / f.name)
    page = _export(tmp_path, tmp_path / DEMO.name, "compare.html", "--compare")
    open_page(browser, page)
    slide_to(browser, 0.5)
    both = ["limb:proposed", "limb:linear"]
    assert sorted(browser.execute_script("return player.visible()")) == sorted(both)
    select = Select(browser.find_element(By.ID, "method"))
    assert [o.text for o in select.options] == ["side by side", "proposed", "linear"]
    select.select_by_value("linear")
    assert browser.execute_script("return player.visible()") == ["limb:linear"]
    _check_clean(browser)

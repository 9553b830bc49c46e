"""Headless Chromium driven by selenium, for the web player's tests: Debian's
``chromium`` and ``chromium-driver`` (installed by ``make test``), WebGL on SwiftShader,
every network name unresolvable and the network emulated offline, so that a page that
fetched anything would fail."""

from __future__ import annotations

import io
import os
import shutil
import time
from pathlib import Path

import numpy as np
import pytest

CHROMIUM = "/usr/bin/chromium"
DRIVER = "/usr/bin/chromedriver"

#: the browser's window (the page's view is this less its header and bar)
WINDOW = (1000, 700)


def have_browser() -> None:
    """Skip (fail under CI=true) unless Chromium, its driver and selenium are here."""
    missing = [p for p in (CHROMIUM, DRIVER) if not Path(p).exists() and not shutil.which(p)]
    try:
        import selenium  # noqa: F401
    except ImportError:
        missing.append("selenium")
    if missing:
        why = f"the browser tests need {', '.join(missing)} (make test installs them)"
        if os.environ.get("CI") == "true":
            pytest.fail(why)
        pytest.skip(why)


def start_browser():  # type: ignore[no-untyped-def]
    """A new headless Chromium with no network."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in (
        "--headless=new",
        "--no-sandbox",
        "--use-gl=angle",
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--no-first-run",
        "--disable-dev-shm-usage",
        f"--window-size={WINDOW[0]},{WINDOW[1]}",
        "--force-device-scale-factor=1",
        "--host-resolver-rules=MAP * ~NOTFOUND",
    ):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(DRIVER), options=options)
    driver.set_network_conditions(
        offline=True, latency=0, download_throughput=0, upload_throughput=0
    )
    return driver


def open_page(driver, path: Path, timeout: float = 60.0) -> None:  # type: ignore[no-untyped-def]
    """Open ``path`` from ``file://`` and wait until the player is ready (fail on its
    error)."""
    driver.get(path.resolve().as_uri())
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        state = driver.execute_script("return window.player ? window.player.ready : null")
        if state is True:
            return
        if state is False:
            pytest.fail(f"the player failed: {driver.execute_script('return window.player.error')}")
        time.sleep(0.1)
    pytest.fail(f"the player was not ready within {timeout} s")


def slide_to(driver, T: float) -> None:  # type: ignore[no-untyped-def]
    """Move the page's slider to ``T`` as a user's drag does (an input event), and wait
    for two frames to be drawn."""
    driver.execute_script(
        "const s = document.getElementById('time'); s.value = String(arguments[0]);"
        "s.dispatchEvent(new Event('input', {bubbles: true}));",
        T,
    )
    drawn(driver)


def drawn(driver) -> None:  # type: ignore[no-untyped-def]
    """Wait until the page has drawn two more frames."""
    driver.execute_async_script(
        "const done = arguments[arguments.length - 1];"
        "requestAnimationFrame(() => requestAnimationFrame(() => done(true)));"
    )


def canvas_image(driver) -> np.ndarray:  # type: ignore[no-untyped-def]
    """(h, w, 3) uint8 of the 3D view's canvas alone."""
    from PIL import Image
    from selenium.webdriver.common.by import By

    png = driver.find_element(By.CSS_SELECTOR, "#view canvas").screenshot_as_png
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def errors(driver) -> list[str]:  # type: ignore[no-untyped-def]
    """The console's errors and warnings since the last call."""
    return [e["message"] for e in driver.get_log("browser") if e["level"] in ("SEVERE", "WARNING")]


def fetched(driver) -> list[str]:  # type: ignore[no-untyped-def]
    """Every resource the page asked for that is not the page itself, data or a blob."""
    urls = driver.execute_script(
        "return performance.getEntriesByType('resource').map((e) => e.name)"
    )
    return [u for u in urls if not u.startswith(("data:", "blob:"))]

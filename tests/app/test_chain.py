"""A chain of stages in the app: one timeline across the pairs, with stage, age and CRL."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.errors import ProjectError
from embryo_viewer.io.chain import load_chain

CHAIN = Path(__file__).resolve().parents[2] / "resources" / "embryo" / "chain_13_23.evc.json"


def test_chain_file_and_its_timeline_labels(tmp_path: Path) -> None:
    c = load_chain(CHAIN)
    assert [s.stage for s in c.stages] == list(range(13, 24)) and c.span == 10
    assert c.locate(0.0) == (0, 0.0) and c.locate(10.0) == (9, 1.0)
    k, t = c.locate(3.25)
    assert k == 3 and abs(t - 0.25) < 1e-12
    a, b = c.stages[3], c.stages[4]
    label = c.label(3.25)
    assert f"{a.stage} → {b.stage}" in label
    assert f"{a.age_days + 0.25 * (b.age_days - a.age_days):.1f} days" in label
    assert f"CRL ≈ {a.crl_mm + 0.25 * (b.crl_mm - a.crl_mm):.1f} mm" in label
    assert c.label(0.0).startswith("Carnegie stage 13 ·")
    bad = tmp_path / "bad.evc.json"
    bad.write_text(CHAIN.read_text().replace('"stage13_14.evp.json"', '"nowhere.evp.json"'))
    with pytest.raises(ProjectError, match=r"projects\[0\] \(13 → 14\): no such file"):
        load_chain(bad)


def test_scrub_across_stages(qtbot) -> None:  # type: ignore[no-untyped-def]
    from embryo_viewer.app.qt.main_window import MainWindow

    w = MainWindow(CHAIN)
    qtbot.addWidget(w)
    w.show()
    qtbot.waitUntil(lambda: len(w.chain_pairs) >= 2, timeout=180_000)
    assert w.ruler.isVisible() and w.ruler.ticks[0] == "13" and w.ruler.ticks[-1] == "23"
    # the ruler's labels sit where the slider's handle reaches each stage
    assert w.ruler.tick_x(0) < w.ruler.tick_x(1) < w.ruler.tick_x(10)
    w.slider.setValue(1400)  # chain time 1.4: stages 14 -> 15 at t = 0.4
    assert w.chain_index == 1 and abs(w.state.t - 0.4) < 1e-9
    project, morphs = w.chain_pairs[1]
    assert w.state.project is project
    np.testing.assert_allclose(
        w.panes["intermediate"].points(), morphs["proposed"].evaluate(0.4), atol=1e-12
    )
    np.testing.assert_allclose(w.panes["target"].points(), project.target.V)
    assert "Carnegie stage 14 → 15 (t = 0.40)" in w.stage_label.text()
    assert "days" in w.stage_label.text() and "CRL" in w.stage_label.text()
    w.slider.setValue(9500)  # a pair not fitted yet: the view stays
    if 9 not in w.chain_pairs:
        assert w.chain_index == 1 and w.slider.value() == 1400
    w.slider.setValue(300)  # back to stages 13 -> 14
    assert w.chain_index == 0 and abs(w.state.t - 0.3) < 1e-9
    w.close()


def test_open_and_recent_dispatch_chains_and_projects(window, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    from embryo_viewer.app.document.recent import add_recent

    opened = []
    files = window.files
    monkeypatch.setattr(files, "open_chain", lambda p: opened.append(("chain", p)) or True)
    monkeypatch.setattr(files, "open_project", lambda p: opened.append(("project", p)) or True)
    add_recent(CHAIN)
    window.files.fill_recent(window.recent_menu)
    window.recent_menu.actions()[0].trigger()  # the chain from Open recent
    window.open_path("x.evp.json")
    assert [k for k, _ in opened] == ["chain", "project"]

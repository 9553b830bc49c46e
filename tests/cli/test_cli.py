"""The embryo-viewer command line, as a user runs it."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from embryo_viewer.cli import main
from embryo_viewer.io.meshes import read_mesh, write_ply
from embryo_viewer.io.project import load_project

PNG = b"\x89PNG\r\n\x1a\n"


def test_morph_writes_frames(
    tmp_path: Path, demo_project_path: Path, capsys: pytest.CaptureFixture
) -> None:
    out = tmp_path / "frames"
    assert (
        main(
            [
                "morph",
                str(demo_project_path),
                "--method",
                "proposed",
                "--steps",
                "4",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    files = sorted(p.name for p in out.glob("frame_*.ply"))
    assert files == [f"frame_{k:04d}.ply" for k in range(5)]
    info = json.loads((out / "frames.json").read_text())
    assert info["method"] == "proposed"
    assert info["t"] == [0.0, 0.25, 0.5, 0.75, 1.0]
    assert len(info["order"]) == 3 and info["residual_rms"] >= 0
    project = load_project(demo_project_path)
    first, last = read_mesh(out / "frame_0000.ply"), read_mesh(out / "frame_0004.ply")
    assert np.array_equal(first.V, project.source.V)
    assert np.array_equal(last.V, project.target.V)
    assert np.array_equal(first.F, project.source.F)
    # the middle frame is the core's W(0.5), not a linear blend
    from embryo_viewer.core.morph.build import build_morphs

    src, dst = project.landmark_arrays()
    morph = build_morphs(project.source, project.target, src, dst, methods=["proposed"])["proposed"]
    np.testing.assert_allclose(read_mesh(out / "frame_0002.ply").V, morph.evaluate(0.5), atol=1e-9)
    assert not np.allclose(
        morph.evaluate(0.5), 0.5 * (project.source.V + project.target.V), atol=1e-3
    )


def test_morph_linear(tmp_path: Path, demo_project_path: Path) -> None:
    out = tmp_path / "lin"
    assert (
        main(
            [
                "morph",
                str(demo_project_path),
                "--method",
                "linear",
                "--steps",
                "2",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    info = json.loads((out / "frames.json").read_text())
    assert info["method"] == "linear" and "order" not in info
    project = load_project(demo_project_path)
    mid = read_mesh(out / "frame_0001.ply").V
    np.testing.assert_allclose(mid, 0.5 * (project.source.V + project.target.V), atol=1e-12)


def test_evaluate_json_and_table(demo_project_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert main(["evaluate", str(demo_project_path), "--steps", "50", "--json"]) == 0
    out = capsys.readouterr().out
    data = json.loads(out)  # exactly one JSON object
    assert set(data) == {"linear", "proposed", "arap"}
    for method in data.values():
        for key in (
            "monotone_edge_ratio",
            "robust_monotone_ratio",
            "edges",
            "non_monotone_edges",
            "max_sign_changes",
            "landmark_residual_rms",
        ):
            assert key in method
    assert len(data["proposed"]["residuals"]) == 6
    assert data["proposed"]["order"] in data["proposed"]["residuals"]
    # the demo is the paper's situation: the proposed path is far more monotone
    assert data["proposed"]["monotone_edge_ratio"] > data["linear"]["monotone_edge_ratio"] + 0.1
    assert data["linear"]["edges"] == load_project(demo_project_path).source.edges.shape[0]
    # which trajectory the criterion chose, why, and against which candidates
    chosen = data["proposed"]["trajectory"]["whole mesh"]
    assert chosen["candidates"][0]["trajectory"] == chosen["chosen"]
    assert any(c["trajectory"] == "linear" for c in chosen["candidates"])
    assert "linear" in chosen["reason"]
    best = max(c["monotone_ratio"] for c in chosen["candidates"] if "refused" not in c)
    assert chosen["candidates"][0]["monotone_ratio"] >= best - 0.01
    assert "paper_monotone_ratio" in chosen["candidates"][0]
    assert "projection" in data["proposed"]


def test_evaluate_table(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    from embryo_viewer.figures import fig3_case

    source, target, _ = fig3_case()
    write_ply(tmp_path / "a.ply", source.V, source.F)
    write_ply(tmp_path / "b.ply", target.V, target.F)
    project = {
        "format": "embryo-viewer-project",
        "version": 1,
        "source": {"mesh": "a.ply"},
        "target": {"mesh": "b.ply"},
        "landmarks": [
            {"name": f"c{i}", "source": source.V[i].tolist(), "target": target.V[i].tolist()}
            for i in range(8)
        ],
    }
    (tmp_path / "p.evp.json").write_text(json.dumps(project))
    assert main(["evaluate", str(tmp_path / "p.evp.json"), "--steps", "20"]) == 0
    out = capsys.readouterr().out
    assert "monotone_edge_ratio" in out and "chosen" in out
    line = next(ln for ln in out.splitlines() if ln.startswith("monotone_edge_ratio"))
    linear, proposed, arap = (float(v) for v in line.split()[1:])
    assert proposed == 1.0 and arap == 1.0 and linear < 1.0
    assert "trajectory chosen by the criterion:" in out
    # the robust ratio beside the paper's, and what the projection did (nothing here:
    # the proposed path is monotone already)
    assert any(ln.startswith("robust_monotone_ratio") for ln in out.splitlines())
    assert "monotone projection: not kept (it did not help)" in out



def test_evaluate_table_says_which_fit_each_partition_used(
    capsys: pytest.CaptureFixture,
) -> None:
    # the bundled 18 -> 19 (its saved build): the head's five landmarks span it, the
    # dorsal trunk's four lie along the midline
    project = Path(__file__).resolve().parents[2] / "resources/embryo/stage18_19.evp.json"
    assert main(["evaluate", str(project), "--steps", "10"]) == 0
    out = capsys.readouterr().out
    lines = out.splitlines()
    first = lines.index("fit of each partition (the landmarks it used):")
    fits = dict(ln.strip().split(": ", 1) for ln in lines[first + 1 : first + 9])
    assert fits["head"].startswith("5 landmarks of the partition, order ")
    assert fits["trunk (dorsal)"].startswith(
        "all landmarks (the partition's 4 lie in one plane, within half a mesh edge)"
    )
    assert fits["tail"].startswith("all landmarks (the partition has 1)")
    # the order shown first is the largest partition's, and says so
    assert "proposed (the fit of its largest partition, head): order " in out

def test_fig3_and_fig4_write_pngs(tmp_path: Path, demo_project_path: Path) -> None:
    assert main(["fig3", "-o", str(tmp_path / "f3.png")]) == 0
    assert (tmp_path / "f3.png").read_bytes()[:8] == PNG
    csv = tmp_path / "rates.csv"
    assert (
        main(
            [
                "fig4",
                str(demo_project_path),
                "-o",
                str(tmp_path / "f4.png"),
                "--csv",
                str(csv),
                "--edges",
                "100-140",
                "1000-1040",
            ]
        )
        == 0
    )
    assert (tmp_path / "f4.png").read_bytes()[:8] == PNG
    lines = csv.read_text().splitlines()
    assert lines[0] == "step,t,linear_a,linear_b,proposed_a,proposed_b"
    assert len([ln for ln in lines if not ln.startswith("#")]) == 101
    assert "a=100-140" in lines[-1]


def test_fig4_chooses_edges_when_none_given(tmp_path: Path, demo_project_path: Path) -> None:
    for f in demo_project_path.parent.iterdir():
        shutil.copy(f, tmp_path / f.name)
    path = tmp_path / "limb.evp.json"
    data = json.loads(path.read_text())
    data.pop("observed_edges")
    path.write_text(json.dumps(data))
    csv = tmp_path / "r.csv"
    assert (
        main(["fig4", str(path), "-o", str(tmp_path / "f.png"), "--csv", str(csv), "--steps", "40"])
        == 0
    )
    header = csv.read_text().splitlines()[0].split(",")
    assert header[2:6] == ["linear_a", "linear_b", "linear_c", "linear_d"]
    rows = np.array(
        [
            [float(v) for v in ln.split(",")]
            for ln in csv.read_text().splitlines()[1:]
            if not ln.startswith("#")
        ]
    )
    linear = rows[:, 2:6]
    # the chosen edges are non-monotone under linear interpolation
    assert ((linear.max(axis=0) > 1e-6) & (linear.min(axis=0) < -1e-6)).all()


@pytest.mark.parametrize(
    ("argv", "match"),
    [
        (["evaluate", "/nonexistent/p.evp.json"], "no such project file"),
        (["morph", "/nonexistent/p.evp.json", "--out", "x"], "no such project file"),
        (["fig4", "RES", "--edges", "1-x"], "is not of the form I-J"),
        (["fig4", "RES", "--edges", "1-99999999"], "out of range"),
        (["evaluate", "RES", "--steps", "0"], "--steps must be between 1 and"),
    ],
)
def test_bad_input_exits_2_with_one_line(
    argv: list, match: str, demo_project_path: Path, capsys: pytest.CaptureFixture
) -> None:
    argv = [str(demo_project_path) if a == "RES" else a for a in argv]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert match in err and "Traceback" not in err


def test_debug_shows_traceback(capsys: pytest.CaptureFixture) -> None:
    assert main(["evaluate", "/nonexistent/p.evp.json", "--debug"]) == 2
    assert "Traceback" in capsys.readouterr().err


def test_target_with_own_connectivity_morphs_end_to_end(
    tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    series = Path(__file__).resolve().parents[2] / "resources" / "embryo"
    project = series / "limb_18_23.evp.json"
    out = tmp_path / "frames"
    assert main(["morph", str(project), "--steps", "2", "--out", str(out)]) == 0
    src, dst = read_mesh(series / "limb18.ply"), read_mesh(series / "limb23.ply")
    last = read_mesh(out / "frame_0002.ply")
    assert np.array_equal(last.F, src.F)  # the source's connectivity all along
    from embryo_viewer.core.geometry.locate import closest_points_fast

    _, d = closest_points_fast(dst.V, dst.F, last.V)
    assert d.max() <= 1e-6 * dst.bbox_diagonal  # W(1) lies on the target
    capsys.readouterr()
    assert main(["evaluate", str(project), "--steps", "10", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    for method in ("linear", "proposed"):
        row = data[method]
        for key in (
            "max_distance_to_target",
            "hausdorff_target_to_result",
            "flipped_faces",
            "min_triangle_quality",
            "partitions",
        ):
            assert key in row
        assert row["max_distance_to_target"] <= 1e-6


@pytest.mark.slow
def test_console_script_and_module(tmp_path: Path) -> None:
    exe = Path(sys.executable).parent / "embryo-viewer"
    for cmd in ([str(exe)], [sys.executable, "-m", "embryo_viewer"]):
        for sub in ([], ["morph"], ["evaluate"], ["fig3"], ["fig4"]):
            res = subprocess.run(
                [*cmd, *sub, "--help"], capture_output=True, text=True, check=False
            )
            assert res.returncode == 0, res.stderr
            assert "usage:" in res.stdout
    res = subprocess.run(
        [str(exe), "evaluate", str(tmp_path / "none.json")],
        capture_output=True,
        text=True,
        check=False,
    )
    assert res.returncode == 2 and res.stderr.startswith("embryo-viewer: error:")


def test_bundled_demo_regenerates_identically(tmp_path: Path, demo_project_path: Path) -> None:
    assert main(["demo-limb", "--out", str(tmp_path)]) == 0
    for f in demo_project_path.parent.iterdir():
        if f.name.endswith(".morphs.npz"):  # the saved build: `make caches`, not the generator
            continue
        assert (tmp_path / f.name).read_bytes() == f.read_bytes(), f.name


def test_mend_folds_flag_asks_the_build_for_it(
    demo_project_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture
) -> None:
    import embryo_viewer.builds as builds_module

    asked: list[bool] = []
    build = builds_module.build_morphs

    def spy(*args, **kwargs):  # type: ignore[no-untyped-def]
        asked.append(kwargs["mend_folds"])
        return build(*args, **kwargs)

    monkeypatch.setattr(builds_module, "build_morphs", spy)
    for flag in ([], ["--mend-folds"]):
        args = ["evaluate", str(demo_project_path), "--steps", "4", "--json", "--no-cache"]
        assert main([*args, *flag]) == 0
    assert asked == [False, True]
    capsys.readouterr()


@pytest.mark.parametrize(
    ("args", "match"),
    [
        (["morph", "{p}", "--steps", "1000000000", "--out", "{o}"], "--steps must be between 1"),
        (["morph", "{p}", "--steps", "0", "--out", "{o}"], "--steps must be between 1"),
        (["evaluate", "{p}", "--eps", "nan"], "--eps must be a finite number"),
        (["evaluate", "{p}", "--eps", "inf"], "--eps must be a finite number"),
        (["screenshot", "{p}", "--size", "0x0", "-o", "{o}.png"], "--size: width and height"),
        (["screenshot", "{p}", "--size", "60000x60000", "-o", "{o}.png"], "--size: width"),
    ],
)
def test_out_of_bounds_arguments_are_one_line_errors_with_exit_2(
    args: list, match: str, demo_project_path: Path, tmp_path: Path, capsys: pytest.CaptureFixture
) -> None:
    argv = [a.format(p=demo_project_path, o=tmp_path / "out") for a in args]
    assert main(argv) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and match in lines[0]
    assert not (tmp_path / "out").exists() and not (tmp_path / "out.png").exists()


def test_evaluate_json_is_strict_json() -> None:
    from embryo_viewer.report import finite

    data = {"a": float("nan"), "b": [1.0, float("inf")], "c": {"d": 2}}
    assert json.loads(json.dumps(finite(data), allow_nan=False)) == {
        "a": None,
        "b": [1.0, None],
        "c": {"d": 2},
    }


@pytest.fixture
def uncached_demo(tmp_path: Path, demo_project_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A copy of the demo without its saved build, whose builds go beside it."""
    monkeypatch.delenv("EMBRYO_VIEWER_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    folder = tmp_path / "demo"
    folder.mkdir()
    for name in ("limb.evp.json", "source.ply", "target.ply"):
        shutil.copy(demo_project_path.parent / name, folder / name)
    return folder / "limb.evp.json"


@pytest.mark.slow
def test_precompute_saves_the_build_and_keeps_an_up_to_date_one(
    uncached_demo: Path, capsys: pytest.CaptureFixture
) -> None:
    project = uncached_demo
    cache = project.with_name("limb.morphs.npz")
    assert main(["precompute", str(project)]) == 0
    assert "built in" in capsys.readouterr().out and cache.exists()
    stamp = cache.stat().st_mtime_ns
    assert main(["precompute", str(project)]) == 0
    assert "up to date" in capsys.readouterr().out and cache.stat().st_mtime_ns == stamp
    assert main(["precompute", str(project), "--force"]) == 0
    assert "built in" in capsys.readouterr().out
    # the other commands read it: no note, the same numbers as a fit without the cache
    assert main(["evaluate", str(project), "--steps", "4", "--json"]) == 0
    out = capsys.readouterr()
    assert "note" not in out.err
    assert main(["evaluate", str(project), "--steps", "4", "--json", "--no-cache"]) == 0
    assert json.loads(capsys.readouterr().out) == json.loads(out.out)


def test_a_corrupt_cache_is_a_note_and_the_command_goes_on(
    uncached_demo: Path, capsys: pytest.CaptureFixture
) -> None:
    project = uncached_demo
    cache = project.with_name("limb.morphs.npz")
    cache.write_bytes(b"PK\x03\x04 cut short")
    assert main(["evaluate", str(project), "--steps", "4", "--json"]) == 0
    err = capsys.readouterr().err
    assert "note:" in err and "limb.morphs.npz: unreadable" in err and "Traceback" not in err
    assert main(["precompute", str(project)]) == 0  # the rebuilt one is up to date
    assert "up to date" in capsys.readouterr().out


def test_no_cache_writes_nothing(uncached_demo: Path, tmp_path: Path) -> None:
    project = uncached_demo
    assert main(["evaluate", str(project), "--steps", "4", "--json", "--no-cache"]) == 0
    assert sorted(p.name for p in project.parent.iterdir()) == [
        "limb.evp.json",
        "source.ply",
        "target.ply",
    ]
    assert not (tmp_path / "xdg").exists()


def test_the_bundled_resources_are_found_from_the_command_line_package() -> None:
    from embryo_viewer.cli.common import bundled_demo, bundled_series, default_project

    assert bundled_demo().is_file() and bundled_demo().name == "limb.evp.json"
    assert (bundled_series() / "models.json").is_file()
    assert default_project().is_file() and default_project().suffixes[-2:] == [".evc", ".json"]


def test_a_target_with_every_face_reversed_is_turned_and_morphs_cleanly(
    tmp_path: Path, capfd: pytest.CaptureFixture
) -> None:
    """Every face of the target reversed: it was read as it was, took 10x as long and
    turned 55% of the faces over on the way with exit 0. Now it is turned outwards when
    read, with a note, and morphs as the right one does."""
    demo = Path(__file__).resolve().parents[2] / "resources" / "demo" / "limb"
    for f in demo.iterdir():
        shutil.copy(f, tmp_path / f.name)
    target = read_mesh(tmp_path / "target.ply")
    write_ply(tmp_path / "target.ply", target.V, target.F[:, ::-1])
    assert main(["evaluate", str(tmp_path / "limb.evp.json"), "--steps", "20", "--json"]) == 0
    out, err = capfd.readouterr()
    assert "faced inwards" in err and "target.ply" in err
    data = json.loads(out)
    assert data["proposed"]["flipped_faces"] == 0 and data["linear"]["flipped_faces"] == 0

"""Camera models: footprint geometry, confusion matrices, presets and the camera TOML's errors."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from uavmap.camera import (
    CameraModel,
    Level,
    adjacent_confusion,
    camera_from_toml,
    camera_to_toml,
    load_camera,
    plot_camera,
    preset,
    rgb,
)
from uavmap.errors import InputError
from uavmap.field import Field, paper_field

DATA = Path(__file__).resolve().parents[1] / "uavmap" / "data" / "cameras"


def _inside(field: Field, cam: CameraModel, plot: int, level: int) -> set[int]:
    """Plots lying entirely inside the picture's ground rectangle, straight from the geometry."""
    w, h = cam.ground_m(level)
    cx, cy = field.centers[plot]
    half = field.plot_size / 2
    out = set()
    for i, (x, y) in enumerate(field.centers):
        if (abs(x - cx) + half <= w / 2 + 1e-3) and (abs(y - cy) + half <= h / 2 + 1e-3):
            out.add(i)
    return out


@pytest.mark.parametrize("plot", [0, 12, 212, 424, 24 + 25 * 8])
def test_footprints_cover_exactly_the_plots_inside_the_picture(plot: int) -> None:
    f = paper_field()
    cam = rgb()
    for level in range(cam.n_levels):
        got = set(cam.footprint(f, plot, level).tolist())
        assert got == _inside(f, cam, plot, level)
        assert plot in got


def test_footprint_sizes_grow_with_altitude_and_clip_at_edges() -> None:
    f = paper_field()
    cam = rgb()
    sizes = [len(cam.footprint(f, 212, lv)) for lv in range(cam.n_levels)]
    assert sizes == sorted(sizes) and sizes[0] == 1 and sizes[-1] == 15 * 11
    rx, ry = cam.block(f, 3)
    assert len(cam.footprint(f, 0, 3)) == (rx + 1) * (ry + 1)  # a corner picture keeps one quadrant


def test_footprint_on_a_masked_field_skips_missing_plots() -> None:
    f = Field.from_mask(["#.###", "#####", "###.#"])
    cam = CameraModel("c", (Level(5.0, footprint=(3, 3), correct=1.0),))
    centre = f.index(2, 1)
    assert centre is not None
    assert len(cam.footprint(f, centre, 0)) == 7  # the 3 x 3 block minus the two holes


def test_plot_camera_is_one_perfect_plot_and_rgb_is_noisy() -> None:
    cam = plot_camera()
    assert cam.is_plot and not rgb().is_plot
    f = Field.grid(4, 3, 7.5)  # any plot size: the footprint is given in plots
    assert cam.footprint(f, 5, 0).tolist() == [5]
    assert np.array_equal(cam.confusion(0, 4), np.eye(4))
    accs = [rgb().correct_probability(i) for i in range(4)]
    assert all(b < a for a, b in zip(accs, accs[1:])) and 0.6 < accs[-1] < 0.8


def test_adjacent_confusion_rows_are_distributions_on_neighbours() -> None:
    c = adjacent_confusion(0.7, 4)
    assert np.allclose(c.sum(axis=1), 1.0)
    assert np.allclose(np.diag(c), 0.7)
    assert c[0, 2] == 0 and c[0, 1] == pytest.approx(0.3) and c[1, 0] == pytest.approx(0.15)


def test_gsd_and_ground_follow_the_field_of_view() -> None:
    cam = rgb()
    w, h = cam.ground_m(1)
    assert w == pytest.approx(2 * 12 * math.tan(math.radians(63.4 / 2)))
    assert h == pytest.approx(2 * 12 * math.tan(math.radians(49.8 / 2)))
    assert cam.gsd_cm(1) == pytest.approx(100 * max(w / 4032, h / 3024))


def test_toml_round_trip_and_shipped_presets(tmp_path: Path) -> None:
    for cam in (rgb(), plot_camera()):
        p = tmp_path / f"{cam.name}.toml"
        p.write_text(camera_to_toml(cam))
        back = camera_from_toml(p)
        assert camera_to_toml(back) == camera_to_toml(cam)
        shipped = camera_from_toml(DATA / f"{cam.name}.toml")
        assert camera_to_toml(shipped) == camera_to_toml(cam)
    assert load_camera(None).is_plot and load_camera("RGB").name == "rgb"


GOOD = """\
[camera]
name = "mine"
fov_deg = [60.0, 45.0]
pixels = [4000, 3000]
accuracy = [[0.5, 0.9], [2.0, 0.5]]

[[camera.level]]
altitude = 5.0

[[camera.level]]
altitude = 15.0
confusion = [[0.8, 0.2], [0.1, 0.9]]
"""


def test_a_user_camera_reads_with_a_confusion_table(tmp_path: Path) -> None:
    p = tmp_path / "cam.toml"
    p.write_text(GOOD)
    cam = load_camera(str(p))
    assert cam.name == "mine" and cam.n_levels == 2
    assert np.allclose(cam.confusion(1, 2), [[0.8, 0.2], [0.1, 0.9]])
    with pytest.raises(InputError, match="model has 4 classes"):
        cam.confusion(1, 4)


@pytest.mark.parametrize("old, new, line, field", [
    ('name = "mine"', 'name = "mine"\nzoom = 3', 3, "camera.zoom"),
    ("altitude = 15.0", "altitude = 15.0\nlens = 1", 12, "camera.level[1].lens"),
    ("altitude = 15.0", "altitude = 2.0", 11, "camera.level[1].altitude"),
    ("fov_deg = [60.0, 45.0]", "fov_deg = [60.0, 200.0]", 3, "camera.fov_deg"),
    ("pixels = [4000, 3000]", "pixels = [4000]", 4, "camera.pixels"),
    ("[0.8, 0.2], [0.1, 0.9]", "[0.8, 0.3], [0.1, 0.9]", 12, "camera.level[1].confusion"),
    ("altitude = 5.0", "altitude = 5.0\ncorrect = 1.5", 9, "camera.level[0].correct"),
    ("altitude = 5.0", "altitude = 5.0\nfootprint = [2, 3]", 9, "camera.level[0].footprint"),
    ("altitude = 5.0", "altitude = -1", 8, "camera.level[0].altitude"),
    ("accuracy = [[0.5, 0.9], [2.0, 0.5]]", "accuracy = [[2.0, 0.9], [0.5, 0.5]]", 5, "camera.accuracy"),
    ("accuracy = [[0.5, 0.9], [2.0, 0.5]]", "", 7, "camera.level[0].correct"),
    ("altitude = 5.0", "correct = 0.5", 7, "camera.level[0].altitude"),
])
def test_bad_camera_files_get_one_line_errors(tmp_path: Path, old: str, new: str, line: int,
                                              field: str) -> None:
    p = tmp_path / "cam.toml"
    assert old in GOOD
    p.write_text(GOOD.replace(old, new, 1))
    with pytest.raises(InputError) as ei:
        camera_from_toml(p)
    e = ei.value
    assert (e.path, e.line, e.field) == (str(p), line, field), e.render()
    assert "\n" not in e.render() and e.render().startswith(f"{p}:{line}: {field}: ")


def test_malformed_toml_and_missing_table(tmp_path: Path) -> None:
    p = tmp_path / "cam.toml"
    p.write_text("[camera\nname = 1\n")
    with pytest.raises(InputError, match="malformed TOML") as ei:
        camera_from_toml(p)
    assert ei.value.line == 1
    p.write_text("[field]\nwidth = 3\n")
    with pytest.raises(InputError, match=r"no \[camera\] table"):
        camera_from_toml(p)
    with pytest.raises(InputError, match="unknown camera"):
        preset("thermal")


def test_a_level_too_low_to_hold_a_plot_is_refused_on_that_field() -> None:
    cam = CameraModel("c", (Level(1.0, correct=1.0),), fov_deg=(60.0, 60.0))
    with pytest.raises(InputError, match="cannot hold one whole 3 m plot"):
        cam.footprint(paper_field(), 0, 0)
    assert cam.footprint(Field.grid(3, 3, 1.0), 4, 0).tolist() == [4]

"""Scenes from Python: every format --world takes, generated worlds, and
errors that carry the command line's message (file, line, key)."""
import os

import pytest

import hphs_sim
from conftest import data


def test_world_yaml():
    w = hphs_sim.load_scene(data("worlds", "maze.yaml"))
    assert w.name == "maze"
    assert w.primitives > 10
    x0, y0, x1, y1 = w.bounds
    assert x1 > x0 and y1 > y0


def test_map_server_map():
    w = hphs_sim.load_scene(data("tests", "data", "two_rooms.yaml"))
    assert w.name == "two_rooms"
    assert w.primitives > 0


def test_sdf_world():
    w = hphs_sim.load_scene(data("tests", "data", "hall.world"))
    assert w.primitives > 0


def test_start_override():
    w = hphs_sim.load_scene(data("worlds", "maze.yaml"), start=(1.0, 2.0, 0.5))
    assert w.start == pytest.approx((1.0, 2.0, 0.5))


@pytest.mark.parametrize("kind", ["maze", "rooms", "hazards"])
def test_generate(kind, tmp_path):
    a = hphs_sim.generate(kind, seed=3, width_m=20, height_m=14)
    b = hphs_sim.generate(kind, seed=3, width_m=20, height_m=14)
    assert a.primitives == b.primitives > 0
    out = tmp_path / "g.yaml"
    a.save(str(out))
    assert hphs_sim.load_scene(str(out)).primitives == a.primitives
    with pytest.raises(hphs_sim.InputError, match="path"):
        a.save(str(out))  # exists, no overwrite


def test_generate_unknown_kind():
    with pytest.raises(hphs_sim.InputError, match="kind"):
        hphs_sim.generate("castle")


def test_missing_file():
    with pytest.raises(hphs_sim.InputError, match="nosuch.yaml"):
        hphs_sim.load_scene("nosuch.yaml")


def test_bad_key_names_file_line_and_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    text = open(data("worlds", "maze.yaml")).read()
    bad.write_text("bogus_key: 1\n" + text)
    with pytest.raises(hphs_sim.InputError) as e:
        hphs_sim.load_scene(str(bad))
    msg = str(e.value)
    assert str(bad) in msg and "bogus_key" in msg and ":1" in msg
    assert isinstance(e.value, ValueError)


def test_bad_map_server_image(tmp_path):
    (tmp_path / "m.yaml").write_text("image: none.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                     "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    with pytest.raises(hphs_sim.InputError, match="none.pgm"):
        hphs_sim.load_scene(str(tmp_path / "m.yaml"))


def test_bad_sdf(tmp_path):
    (tmp_path / "w.world").write_text("<sdf version='1.6'><world name='w'><model name='m'>")
    with pytest.raises(hphs_sim.InputError, match="w.world"):
        hphs_sim.load_scene(str(tmp_path / "w.world"))


def test_bad_start():
    with pytest.raises(hphs_sim.InputError, match="start"):
        hphs_sim.load_scene(data("worlds", "maze.yaml"), start=(1.0,))

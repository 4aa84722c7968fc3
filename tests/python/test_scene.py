"""semta.Scene: the loader, --set, validation and the writer of the CLI."""
import pytest

import semta


def test_default_scene_and_set():
    s = semta.Scene.default()
    assert s["multi.simulation_time"] == 10.0
    t = s.set("multi.simulation_time", 2.5).set("radar.prf=5000")
    assert t["multi.simulation_time"] == 2.5 and t["radar.prf"] == 5000
    assert t.overrides == ("multi.simulation_time=2.5", "radar.prf=5000")
    assert s["multi.simulation_time"] == 10.0  # immutable
    assert semta.Scene.default(set={"target.rcs.n_sc": 8})["target.rcs.n_sc"] == 8


def test_resolved_toml_loads_back_to_the_same_scene():
    s = semta.Scene.default(set={"radar.prf": 5000})
    text = s.to_toml()
    again = semta.Scene.from_toml(text, name="resolved.toml")
    assert again.to_dict() == s.to_dict()


def test_bad_key_names_the_key():
    with pytest.raises(semta.SceneError) as e:
        semta.Scene.default().set("radar.prff", 1)
    assert e.value.key == "radar.prff"
    assert e.value.override == "radar.prff=1"
    assert "did you mean prf" in str(e.value)
    assert isinstance(e.value, ValueError)


def test_bad_value_in_a_file_names_file_line_and_key(tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text("[radar]\nprf = -5\n")
    with pytest.raises(semta.SceneError) as e:
        semta.Scene.from_file(f)
    assert (e.value.file, e.value.line, e.value.key) == (str(f), 2, "radar.prf")


def test_unknown_key_in_toml_text():
    with pytest.raises(semta.SceneError) as e:
        semta.Scene.from_toml("[radar]\nprff = 1\n", name="inline.toml")
    assert (e.value.file, e.value.line, e.value.key) == ("inline.toml", 2, "radar.prff")


def test_plan_is_a_structure():
    p = semta.Scene.default(set={"multi.simulation_time": 2.0}).plan()
    assert p.chain and p.frames == 78
    assert p.decisions["multistatic"] is True
    assert any(st.included for st in p.stages) and p.device_bytes > 0
    assert sum(b.bytes for b in p.buffers) == p.device_bytes
    assert "stage" in str(p).lower() or len(str(p)) > 100

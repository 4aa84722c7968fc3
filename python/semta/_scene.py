"""semta.Scene: a scene as `semta run` loads it (the built-in default, a
file, or TOML text) with `--set` overrides, validated by the library's own
loader; its resolved TOML and its plan."""
from dataclasses import dataclass, field
from pathlib import Path

from . import _toml
from ._native import native

try:
    import tomllib
except ImportError:  # Python < 3.11
    import tomli as tomllib


@dataclass(frozen=True)
class PlanStage:
    name: str
    included: bool
    reason: str


@dataclass(frozen=True)
class PlanBuffer:
    name: str
    stage: str
    shape: str
    bytes: int


@dataclass(frozen=True)
class Plan:
    """What a run of the scene does (engine::Plan; `semta plan` prints `text`)."""
    chain: str
    precision: str
    frames: int
    skipped_frames: int
    unit_lanes: int
    device_bytes: int
    decisions: dict
    stages: list = field(repr=False)
    buffers: list = field(repr=False)
    warnings: list
    text: str = field(repr=False)

    def stage(self, name):
        return next((s for s in self.stages if s.name == name), None)

    def __str__(self):
        return self.text


def _override(key, value):
    if value is None:  # "section.key=value" as typed after --set
        if "=" not in key:
            raise TypeError(f"set({key!r}): expected set('section.key', value) or set('section.key=value')")
        return key
    return f"{key}={_toml.value(value)}"


class Scene:
    """A loaded, validated scene. Immutable: `set` returns a new scene.

    Scene.default(), Scene.from_file(path), Scene.from_toml(text) load one;
    each takes `set=` ({"radar.prf": 5000} or ["radar.prf=5000"]), applied as
    `--set` is. A bad key or value raises semta.SceneError.
    """

    def __init__(self, _kind, _origin, _overrides=(), _native=None):
        self._kind, self._origin, self._overrides = _kind, _origin, tuple(_overrides)
        if _native is not None:
            self._native = _native
            return
        n = native()
        overrides = list(self._overrides)
        if _kind == "default":
            self._native = n.load_default_scene(overrides)
        elif _kind == "file":
            self._native = n.load_scene_file(str(_origin), overrides)
        else:
            text, source = _origin
            self._native = n.parse_scene(text, source, overrides)

    @classmethod
    def default(cls, set=None):
        """The built-in default scene (scenarios/default.toml)."""
        return cls("default", None, _overrides_of(set))

    @classmethod
    def from_file(cls, path, set=None):
        return cls("file", Path(path), _overrides_of(set))

    @classmethod
    def from_toml(cls, text, name="<string>", set=None):
        """A scene from TOML text; `name` stands for the file in messages."""
        return cls("text", (text, name), _overrides_of(set))

    @classmethod
    def resolved(cls, native_scene):
        """The scene of a run (semta._semta.Scene): `set` on it starts from its resolved TOML."""
        text = native().scene_toml(native_scene)
        return cls("text", (text, native_scene.source), (), _native=native_scene)

    def set(self, key, value=None):
        """This scene with `section.key` set as `--set section.key=value` sets it.

        set("radar.prf", 5000), set("radar.prf=5000") or set({"radar.prf": 5000, ...}).
        """
        if isinstance(key, (dict, list, tuple)):
            more = _overrides_of(key)
        else:
            more = (_override(key, value),)
        return Scene(self._kind, self._origin, self._overrides + more)

    @property
    def overrides(self):
        """The `--set` overrides, in order, as section.key=value strings."""
        return self._overrides

    @property
    def source(self):
        return self._native.source

    def to_toml(self):
        """The resolved scene (every default filled in), as a run's scenario.toml."""
        return native().scene_toml(self._native)

    def to_dict(self):
        return tomllib.loads(self.to_toml())

    def __getitem__(self, key):
        """The resolved value of "section.key" (e.g. "radar.prf", "target.rcs.n_sc")."""
        section, _, name = key.rpartition(".")
        table = self.to_dict()
        for part in section.split(".") if section else ():
            table = table.get(part, {})
        if name not in table:
            raise KeyError(key)
        return table[name]

    def plan(self):
        """engine::make_plan of the scene: its decisions, stages and device buffers."""
        d = native().plan(self._native)
        return Plan(chain=d["chain"], precision=d["precision"], frames=d["frames"],
                    skipped_frames=d["skipped_frames"], unit_lanes=d["unit_lanes"],
                    device_bytes=d["device_bytes"], decisions=d["decisions"],
                    stages=[PlanStage(**s) for s in d["stages"]],
                    buffers=[PlanBuffer(**b) for b in d["buffers"]],
                    warnings=list(d["warnings"]), text=d["text"])

    def __repr__(self):
        where = {"default": "default", "file": str(self._origin), "text": self._origin[1] if self._kind == "text" else ""}[self._kind]
        return f"semta.Scene({where!r}, overrides={list(self._overrides)!r})"


def _overrides_of(s):
    if s is None:
        return ()
    if isinstance(s, str):
        return (_override(s, None),)
    if isinstance(s, dict):
        return tuple(_override(k, v) for k, v in s.items())
    return tuple(_override(x, None) for x in s)


def scene_of(scene, set=None):
    """What semta.run takes as a scene: a Scene, a path, or None (the default)."""
    if scene is None:
        s = Scene.default()
    elif isinstance(scene, Scene):
        s = scene
    elif isinstance(scene, (str, Path)):
        s = Scene.from_file(scene)
    else:
        raise TypeError(f"expected a semta.Scene, a scene file or None, got {type(scene).__name__}")
    return s.set(set) if set else s

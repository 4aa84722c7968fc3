"""semta.SceneError: a scene that does not load, with what the message names."""
import re

# The loader's one line (host/scenario/loader.cpp, validate.cpp):
#   FILE:LINE: [section] key: expected ..., got ...
#   FILE:LINE: unknown key [section] key (did you mean ...?)
#   --set section.key=value: ...
_FILE_LINE = re.compile(r"^(?P<file>[^\n]*?):(?P<line>\d+): ")
_SET = re.compile(r"^--set (?P<key>[^=:\s]+)(?:=[^\n]*?)?: ")
_KEY = re.compile(r"\[(?P<section>[\w.]+)\] (?P<name>\w+)(?=:|\s\(|$)")


class SceneError(ValueError):
    """A scene (file, TOML text or a `set` override) that semta refuses.

    A ValueError whose message is the line `semta run` prints; `key` is
    "section.name" where the message names one, `file` and `line` where the
    problem is in a file (None for an override: `override` holds it).
    """

    def __init__(self, message):
        super().__init__(message)
        self.message = message
        self.file = self.line = self.key = self.override = None
        m = _SET.match(message)
        if m:
            self.override = message[len("--set "):m.end() - 2]
            self.key = m.group("key")
        else:
            m = _FILE_LINE.match(message)
            if m:
                self.file, self.line = m.group("file"), int(m.group("line"))
        k = _KEY.search(message)
        if k:
            self.key = f"{k.group('section')}.{k.group('name')}"

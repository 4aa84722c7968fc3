#!/usr/bin/env python3
"""The seed of the upload fuzz target (corpus/upload/seed_unit_0): unit 0's
upload that `semta run --post` left in a run's spool, as the multipart body
the target reads (boundary semta-fuzz-boundary), with the scene's comment
lines dropped (they are half the bytes and only exercise the TOML lexer's
comments).

    semta run --out /tmp/seedrun --set multi.simulation_time=0.2 \\
        --set simulation.timestampfile=false --set simulation.filename=seed \\
        --seed 5 --post http://127.0.0.1:1
    tests/fuzz/make_upload_seeds.py /tmp/seedrun/seed/spool tests/fuzz/corpus/upload
"""
import json
import pathlib
import sys

BOUNDARY = "semta-fuzz-boundary"


def body(files):
    out = []
    for name in sorted(files):
        content = files[name]
        if name == "scenario.toml":
            content = "".join(l for l in content.splitlines(True) if not l.lstrip().startswith("#"))
        out.append(f"--{BOUNDARY}\r\nContent-Disposition: form-data; name=\"{name}\"; filename=\"{name}\"\r\n"
                   f"Content-Type: text/plain\r\n\r\n{content}\r\n")
    out.append(f"--{BOUNDARY}--\r\n")
    return "".join(out)


def main():
    spool, corpus = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    corpus.mkdir(parents=True, exist_ok=True)
    for entry in sorted(spool.glob("unit_*.json")):
        j = json.loads(entry.read_text())
        if j["unit"] == 0:  # the target uploads as unit 0
            (corpus / "seed_unit_0").write_bytes(body(j["files"]).encode())


if __name__ == "__main__":
    main()

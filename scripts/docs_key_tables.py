#!/usr/bin/env python3
"""Rewrites the key tables of docs/evolve.md ("### Every key") from `evovox evolve --list-keys`.

    scripts/docs_key_tables.py build/evovox

The key table in the code is the source (base/keys.h); tests/experiment/test_config.cpp checks
that the docs hold one row per key as the table declares it, so run this after adding a key.
"""
import pathlib
import subprocess
import sys

root = pathlib.Path(__file__).resolve().parent.parent
doc = root / "docs" / "evolve.md"
lines = subprocess.run([sys.argv[1], "evolve", "--list-keys"], check=True, capture_output=True,
                       text=True).stdout.splitlines()

sections = []  # (section, [rows])
for head, body in zip(lines[0::2], lines[1::2]):
    key, default = head.split(" = ", 1)
    kind, rest = body.strip().split("; ", 1)
    accepted, meaning = rest.split(". ", 1)
    section = key.rsplit(".", 1)[0]
    if not sections or sections[-1][0] != section:
        sections.append((section, []))
    sections[-1][1].append(f"| `{key}` | `{default}` | {kind}, {accepted} | {meaning} |")

out = ["### Every key", ""]
for section, rows in sections:
    out += [f"**[{section}]**", "", "| key | default | accepted | meaning |", "|---|---|---|---|", *rows, ""]

text = doc.read_text()
start = text.index("### Every key")
end = text.index("\nNot keys:", start)
doc.write_text(text[:start] + "\n".join(out) + text[end:])

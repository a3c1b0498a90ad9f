#!/usr/bin/env python3
"""Rewrites the option tables of docs/cli.md from the built CLI.

Each table follows a line `<!-- the table is `flowlens-cli help COMMAND --markdown` ... -->`;
it is replaced by what that command prints now. CliDocsTest fails until the tables match.

    python3 docs/refresh_cli_tables.py build/app/cli/flowlens-cli
"""
import pathlib
import re
import subprocess
import sys

cli = sys.argv[1] if len(sys.argv) > 1 else "build/app/cli/flowlens-cli"
doc = pathlib.Path(__file__).with_name("cli.md")
marker = re.compile(r"^<!-- the table is `flowlens-cli help ([a-z]+) --markdown`")
lines = doc.read_text().split("\n")
out = []
i = 0
while i < len(lines):
    out.append(lines[i])
    m = marker.match(lines[i])
    i += 1
    if not m:
        continue
    while i < len(lines) and lines[i].startswith("|"):
        i += 1  # the old table
    table = subprocess.run([cli, "help", m.group(1), "--markdown"], capture_output=True,
                           text=True, check=True).stdout
    out.extend(table.rstrip("\n").split("\n"))
doc.write_text("\n".join(out))

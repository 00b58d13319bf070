"""The README's Python examples run as written, in order, from the repository root."""

from __future__ import annotations

import os
import re

from conftest import ROOT


def test_readme_python_examples_run(tmp_path, monkeypatch):
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) >= 5
    monkeypatch.chdir(ROOT)
    out = tmp_path / "out"
    source = "\n".join(blocks).replace('"out/', f'"{out}{os.sep}')
    namespace: dict = {}
    exec(compile(source, "README.md", "exec"), namespace)
    assert (out / "results.xml").is_file()
    assert namespace["status"] == 0

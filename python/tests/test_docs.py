"""The examples of docs/python.md run as written: every ```python block, in
order, in one namespace (a block after a `<!-- sketch: ... -->` line is
skipped: it needs a real cluster)."""

import re

import pytest

from conftest import ROOT

pytest.importorskip("pymoo")
pytest.importorskip("distributed")


def blocks():
    text = (ROOT / "docs" / "python.md").read_text()
    out = []
    for m in re.finditer(r"(?ms)^(<!-- sketch:[^\n]*-->\n)?```python\n(.*?)^```", text):
        if m.group(1) is None:
            out.append(m.group(2))
    return out


def test_docs_examples_run(tmp_path, monkeypatch, capsys):
    code = blocks()
    assert len(code) >= 6
    monkeypatch.chdir(tmp_path)
    ns = {"__name__": "__docs__"}
    for i, block in enumerate(code):
        exec(compile(block, f"docs/python.md block {i + 1}", "exec"), ns)
    printed = capsys.readouterr().out
    assert "outside its bounds" in printed
    assert (tmp_path / "out" / "dask-opt" / "pareto.csv").exists()

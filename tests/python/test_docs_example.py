"""Runs the worked example of docs/python.md exactly as written (from the repository root)."""
import os
import re
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def test_docs_python_example_runs(tmp_path):
    with open(os.path.join(ROOT, "docs", "python.md")) as f:
        text = f.read()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert blocks, "docs/python.md has no python block"
    script = tmp_path / "example.py"
    script.write_text("\n".join(blocks))
    env = dict(os.environ, STARALGO_EXAMPLE_OUT=str(tmp_path))
    out = subprocess.run([sys.executable, str(script)], cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    assert "score" in out.stdout
    svg = (tmp_path / "score.svg").read_text()
    assert svg.startswith("<svg") and svg.count("<circle") == 20  # one point per game

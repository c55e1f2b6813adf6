"""The README's Python tour runs and says true things."""

import re
from pathlib import Path

README = (Path(__file__).resolve().parents[1] / "README.md").read_text()


def test_quick_start_holds_two_commands():
    block = re.search(r"^##\s+Quick start.*?```bash\n(.*?)```", README, re.S | re.M).group(1)
    lines = [ln for ln in block.splitlines() if ln.strip() and not ln.strip().startswith("#")]
    assert len(lines) == 2
    assert lines[0].endswith("suspension-ss demo") and lines[1].endswith("python -m pytest")


def test_python_blocks_run():
    blocks = re.findall(r"```python\n(.*?)```", README, re.S)
    assert blocks
    for code in blocks:
        namespace = {}
        exec(compile(code, "README.md", "exec"), namespace)
        if "model" in namespace:
            w = namespace["model"].natural_frequencies
            assert round(w[0], 3) == 8.705 and round(w[1], 2) == 74.98  # the README's comment

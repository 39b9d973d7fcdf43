"""The README's Python examples run as printed."""

import os
import re


def test_readme_example_runs(capsys):
    text = open(os.path.join(os.path.dirname(__file__), "..", "README.md"), encoding="utf-8").read()
    scope = {}
    for code in re.findall(r"```python\n(.*?)```", text, re.S):
        exec(compile(code, "README.md", "exec"), scope)
    c = scope["c"]
    assert c.regime == "inflectional" and scope["pts"].shape == (1000, 2)
    assert scope["svg"].startswith("M 0 0 C")
    assert "inflectional" in capsys.readouterr().out
    assert scope["res"].status == "ok" and len(scope["res"]) >= 1

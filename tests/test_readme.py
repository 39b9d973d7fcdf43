"""The README's five-line example runs as printed."""

import os
import re


def test_readme_example_runs(capsys):
    text = open(os.path.join(os.path.dirname(__file__), "..", "README.md"), encoding="utf-8").read()
    code = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    scope = {}
    exec(compile(code, "README.md", "exec"), scope)
    c = scope["c"]
    assert c.regime == "inflectional" and scope["pts"].shape == (1000, 2)
    assert scope["svg"].startswith("M 0 0 C")
    assert "inflectional" in capsys.readouterr().out

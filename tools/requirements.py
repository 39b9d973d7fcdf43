"""Print the requirements of pyproject.toml, the dependencies and every
extra, one per line: the Makefile's set-up installs exactly these, so the
versions are written once (pyproject.toml)."""

import sys

try:
    import tomllib
except ImportError:  # Python < 3.11
    import tomli as tomllib  # type: ignore[no-redef]

with open(sys.argv[1] if len(sys.argv) > 1 else "pyproject.toml", "rb") as f:
    project = tomllib.load(f)["project"]
reqs = list(project["dependencies"]) + [r for extra in project["optional-dependencies"].values() for r in extra]
print("\n".join(dict.fromkeys(reqs)))

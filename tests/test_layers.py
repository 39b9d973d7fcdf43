"""The crates' modules form floors: no module imports, directly or through
others, a module that imports it back (the issue's "no import circle").

Edges are the `crate::m` / `super::m` paths in code (comments and doc
links excluded); a path through a crate-root re-export (`crate::Status`) is
followed to the module that defines the name (the `pub use` in lib.rs).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

CRATES = sorted(p for p in (Path(__file__).parent.parent / "crates").iterdir() if (p / "src").is_dir())
PATH = re.compile(r"\b(crate|super)::((?:[a-z_][a-z0-9_]*::)*)(\{[^}]*\}|[A-Za-z_][A-Za-z0-9_]*)")
REEXPORT = re.compile(r"pub use ([a-z_][a-z0-9_]*)::(?:\{([^}]*)\}|([A-Za-z_][A-Za-z0-9_]*))\s*;", re.S)


def code(text: str) -> str:
    """The text without `//` comments (doc comments included)."""
    return "\n".join(line.split("//", 1)[0] for line in text.splitlines())


def modules(src: Path) -> dict[str, Path]:
    """Module path (`spline::newton`) for each file; `lib.rs` is the root ""."""
    out = {}
    for f in src.rglob("*.rs"):
        parts = list(f.relative_to(src).with_suffix("").parts)
        if parts[-1] in ("mod", "lib", "main"):
            parts.pop()
        out["::".join(parts)] = f
    return out


def reexports(lib: Path) -> dict[str, str]:
    """Name re-exported at the crate root -> the module it comes from."""
    out = {}
    for m in REEXPORT.finditer(code(lib.read_text())):
        names = m.group(2) or m.group(3)
        for name in re.split(r"[\s,]+", names):
            if name:
                out[name] = m.group(1)
    return out


def graph(crate: Path) -> dict[str, set[str]]:
    """Module -> the crate's modules it names in code."""
    mods = modules(crate / "src")
    roots = reexports(crate / "src" / "lib.rs")
    edges: dict[str, set[str]] = {m: set() for m in mods}
    for name, f in mods.items():
        if not name:
            continue
        parent = name.rsplit("::", 1)[0] if "::" in name else ""
        if f.name == "mod.rs":
            parent = name
        for m in PATH.finditer(code(f.read_text())):
            base = "" if m.group(1) == "crate" else parent
            segs = [s for s in m.group(2).split("::") if s]
            tail = m.group(3)
            targets = []
            path = "::".join(([base] if base else []) + segs)
            if tail.startswith("{"):
                items = [i.strip().split("::")[0] for i in tail[1:-1].split(",") if i.strip()]
            else:
                items = [tail]
            for item in items:
                full = f"{path}::{item}" if path else item
                if full in mods:
                    targets.append(full)
                elif path in mods and path:
                    targets.append(path)
                elif not path and item in roots:
                    targets.append(roots[item])
            for t in targets:
                # A submodule using its parent's items is the tree, not a circle.
                if t != name and not name.startswith(t + "::") and t in mods:
                    edges[name].add(t)
    return edges


def cycle(edges: dict[str, set[str]]) -> list[str] | None:
    """One import circle, as the modules along it, or None."""
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(m: str) -> list[str] | None:
        state[m] = 1
        stack.append(m)
        for t in sorted(edges.get(m, ())):
            if state.get(t) == 1:
                return stack[stack.index(t) :] + [t]
            if t not in state and (found := visit(t)):
                return found
        stack.pop()
        state[m] = 2
        return None

    for m in sorted(edges):
        if m not in state and (found := visit(m)):
            return found
    return None


@pytest.mark.parametrize("crate", CRATES, ids=lambda p: p.name)
def test_no_import_circle(crate: Path) -> None:
    found = cycle(graph(crate))
    assert found is None, f"{crate.name}: import circle " + " -> ".join(found or [])


def test_the_checker_sees_a_circle(tmp_path: Path) -> None:
    """The checker itself: a two-module circle through a root re-export."""
    src = tmp_path / "src"
    src.mkdir()
    (src / "lib.rs").write_text("mod a;\nmod b;\npub use b::{Thing, Other};\n")
    (src / "a.rs").write_text("use crate::Thing;\n/// [`crate::b`] in a doc link is no edge\n")
    (src / "b.rs").write_text("pub struct Thing;\nfn f() { crate::a::g(); }\n")
    assert cycle(graph(tmp_path)) == ["a", "b", "a"]
    (src / "b.rs").write_text("pub struct Thing;\n// crate::a::g() in a comment\n")
    assert cycle(graph(tmp_path)) is None

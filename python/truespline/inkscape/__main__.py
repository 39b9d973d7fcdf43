"""``python -m truespline.inkscape EFFECT [inkex arguments] FILE``: what the
launchers that ``truespline inkscape-install`` writes run (EFFECT is
``spline`` or ``fit``)."""

import sys

from truespline.inkscape import find_inkex


def main() -> None:
    find_inkex()
    from truespline.inkscape.effects import BY_KEY

    if len(sys.argv) < 2 or sys.argv[1] not in BY_KEY:
        sys.exit(f"usage: python -m truespline.inkscape {{{','.join(BY_KEY)}}} [options] FILE")
    BY_KEY[sys.argv[1]]().run(sys.argv[2:])


if __name__ == "__main__":
    main()

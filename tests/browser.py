"""Shared helpers of the browser tests (Playwright driving Debian's
Chromium, which `make test` installs when missing)."""

import os
import shutil

CHROMIUM = os.environ.get("TRUESPLINE_CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
ARTIFACTS = os.path.join(os.path.dirname(__file__), os.pardir, "build", "test-artifacts")


def wait_settled(pg, rev_before):
    """Wait until the page has drawn an answer after revision ``rev_before``
    and no request is in flight or pending."""
    pg.wait_for_function(f"Number(document.body.dataset.rev) > {rev_before} && !inflight && !pending")

import os
import socket
import sys
import threading
import time

import pytest
import uvicorn

# Let the tests import their shared helpers (reference.py) by name.
sys.path.insert(0, os.path.dirname(__file__))


@pytest.fixture(scope="module")
def server():
    """A live ``truespline serve`` (uvicorn, loopback, a free port): its URL."""
    from truespline.server.app import create_app

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    srv = uvicorn.Server(uvicorn.Config(create_app(), host="127.0.0.1", port=port, log_level="warning"))
    t = threading.Thread(target=srv.run, daemon=True)
    t.start()
    for _ in range(200):
        if srv.started:
            break
        time.sleep(0.05)
    assert srv.started, "server did not start"
    yield f"http://127.0.0.1:{port}"
    srv.should_exit = True
    t.join(5)


@pytest.fixture(scope="module")
def page(server):
    """A Chromium page (1400×900) driven by Playwright."""
    from browser import CHROMIUM

    # Not a skip: `make test` installs Chromium, so a missing one is a failure.
    assert CHROMIUM, "Chromium not found: install Debian's chromium (make test does) or set TRUESPLINE_CHROMIUM"
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        pg = browser.new_page(viewport={"width": 1400, "height": 900}, accept_downloads=True)
        yield pg
        browser.close()

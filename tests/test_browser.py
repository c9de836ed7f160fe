"""Build the book and open every chapter in headless Chromium (Debian's package, via Playwright).

Asserts for each page: math rendered (no raw ``\\(`` or ``$$`` left), every ``<img>`` loaded, no
JavaScript console error, no request leaving localhost; on the friction chapter, a rendered
slider. Screenshots go to ``_build/screenshots/``.
"""

from __future__ import annotations

import functools
import http.server
import shutil
import subprocess
import sys
import threading
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
SHOTS = ROOT / "_build" / "screenshots"
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"

pytestmark = pytest.mark.browser


def _chapters() -> list[str]:
    """Documents listed in _toc.yml, in order (without suffix)."""
    import yaml

    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [toc["root"]]
    for part in toc.get("parts", []):
        files += [c["file"] for c in part.get("chapters", [])]
    return files


@pytest.fixture(scope="module")
def site():
    jb = Path(sys.executable).with_name("jupyter-book")
    shutil.rmtree(HTML, ignore_errors=True)
    proc = subprocess.run(
        [str(jb), "build", str(ROOT), "-W", "--keep-going"],
        capture_output=True, text=True, cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-2000:]
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(HTML))

    class Quiet(handler.func):  # type: ignore[name-defined]
        def log_message(self, *args):  # keep pytest output clean
            pass

    server = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(Quiet, directory=str(HTML))
    )
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()


@pytest.fixture(scope="module")
def browser():
    if not Path(CHROMIUM).exists():
        pytest.fail("Debian's chromium is not installed (tools/dev.sh test installs it)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(
            executable_path=CHROMIUM,
            args=[
                "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                "--disable-background-networking", "--disable-component-update", "--disable-sync",
            ],
        )
        yield b
        b.close()


def test_book_has_chapters():
    chapters = _chapters()
    assert chapters[0] == "book/intro"
    for doc in chapters:
        assert any((ROOT / f"{doc}{ext}").exists() for ext in (".md", ".ipynb")), doc


@pytest.mark.parametrize("doc", _chapters())
def test_page_renders_offline(site, browser, doc):
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    errors: list[str] = []
    external: list[str] = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))

    def route(r):
        if r.request.url.startswith(site) or r.request.url.startswith("data:"):
            r.continue_()
        else:
            external.append(r.request.url)
            r.abort()

    page.route("**/*", route)
    page.goto(f"{site}/{doc}.html", wait_until="load")
    if page.locator("script[src*='mathjax/tex-chtml.js']").count():
        page.wait_for_function(
            "() => window.MathJax && MathJax.startup && MathJax.startup.promise", timeout=30000
        )
        page.evaluate("() => MathJax.startup.promise")
    page.wait_for_load_state("networkidle")
    text = page.inner_text("main")
    assert "\\(" not in text and "$$" not in text, f"raw math left on {doc}"
    broken = page.evaluate(
        "() => Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0))"
        ".map(i => i.src)"
    )
    assert not broken, f"images not loaded on {doc}: {broken}"
    if doc.endswith("01_friction"):
        page.wait_for_selector(".widget-slider", timeout=30000)
        assert page.locator(".widget-slider").count() >= 3
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SHOTS / f"{doc.replace('/', '_')}.png"), full_page=True)
    page.close()
    assert not external, f"{doc} requested outside resources: {external}"
    assert not errors, f"console errors on {doc}: {errors}"

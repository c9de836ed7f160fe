#!/usr/bin/env bash
# The two set-up commands of the README:
#   bash tools/dev.sh book   -> environment + install + build the rendered book into _build/html
#   bash tools/dev.sh test   -> environment + install + every test (ruff, unit, nbval, browser:
#                               the built book in Chromium, the chapters run in JupyterLab)
# Both work on a fresh machine with Python >= 3.11 and the package registries.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
PY="${PYTHON:-python3}"
VENV="$root/.venv"

setup_env() {  # $1 = pip extra
  if [ ! -x "$VENV/bin/python" ]; then
    "$PY" -m venv "$VENV"
  fi
  "$VENV/bin/python" -m pip install --quiet --upgrade pip
  "$VENV/bin/python" -m pip install --quiet -e ".[$1]"
  bash tools/vendor.sh
}

build_book() {
  rm -rf _build/html
  "$VENV/bin/jupyter-book" build . -W --keep-going
}

ensure_chromium() {
  if ! command -v chromium >/dev/null 2>&1; then
    echo "installing Debian's chromium for the browser test"
    if [ "$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq chromium >/dev/null
  fi
}

case "${1:-}" in
  book)
    setup_env book
    build_book
    echo "book built: $root/_build/html/index.html"
    ;;
  test)
    setup_env test
    "$VENV/bin/ruff" check src tests benchmarks book
    # one BLAS thread per worker: the tests run on two processes of a 2-core machine
    export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
    step() {  # $1 = what; the rest = the command; prints how long it took
      local what="$1" t0=$SECONDS
      shift
      "$@"
      echo "dev.sh test: $what took $((SECONDS - t0)) s"
    }
    # unit tests, then every chapter notebook re-executed (nbval)
    step "unit tests" "$VENV/bin/pytest" -q -n 2 tests -m "not browser"
    step "nbval" "$VENV/bin/pytest" -q -n 2 --dist loadfile --nbval-lax \
      --nbval-sanitize-with tests/nbval_sanitize.cfg book
    # the browser checks, in Debian's chromium: the built book at 1280 and 390 px
    # (tests/test_browser.py reads _build/html), then every chapter run in a real JupyterLab
    # on localhost, offline (tests/test_jupyterlab.py: Restart & Run All, no raw MyST,
    # solutions folded, every explorer control answers)
    ensure_chromium
    step "book build" build_book
    DRILLTUTOR_BOOK_BUILT=1 step "static book in chromium" \
      "$VENV/bin/pytest" -q -n 2 tests/test_browser.py -m browser
    step "chapters in JupyterLab" "$VENV/bin/pytest" -q -n 2 tests/test_jupyterlab.py -m browser
    ;;
  *)
    echo "usage: bash tools/dev.sh book|test" >&2
    exit 2
    ;;
esac

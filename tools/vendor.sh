#!/usr/bin/env bash
# Install the book's JavaScript from the npm registry (pinned in tools/vendor/package-lock.json)
# and lay it out under book/_vendor, which Sphinx copies into _build/html/_static.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
cd "$here/vendor"
if [ ! -d node_modules/mathjax/es5 ] || [ ! -f node_modules/@jupyter-widgets/html-manager/dist/embed-amd.js ]; then
  npm ci --no-audit --no-fund --ignore-scripts >/dev/null
fi
out="$root/book/_vendor"
rm -rf "$out"
mkdir -p "$out/mathjax" "$out/widgets"
cp -r node_modules/mathjax/es5/. "$out/mathjax/"
cp -r node_modules/@jupyter-widgets/html-manager/dist/. "$out/widgets/"
cp node_modules/requirejs/require.js "$out/widgets/require.js"
echo "vendored MathJax $(node -p "require('./node_modules/mathjax/package.json').version"), html-manager $(node -p "require('./node_modules/@jupyter-widgets/html-manager/package.json').version") into book/_vendor"

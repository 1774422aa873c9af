#!/usr/bin/env bash
# Installs what building and testing fuzzynav needs, skipping whatever is
# already present, so a rerun on a prepared machine costs a few seconds.
#
#   - the wasm32-unknown-unknown target
#   - Debian's chromium, chromium-driver (headless tests), binaryen (wasm-opt)
#     and fonts-dejavu-core (the text of `fuzzynav figure`'s PNGs)
#   - wasm-bindgen-cli at exactly the wasm-bindgen version in Cargo.lock
#   - wasm-pack (runs the wasm tests in headless Chromium)
#   - trunk 0.21.14 (builds and serves the page; 0.22 needs a newer rustc)
#   - the end-to-end tests' npm packages (playwright-core, no browser download)
#   - the page's build tools (tools/package.json: binaryen, esbuild), which
#     Trunk's post_build hook (scripts/post-build.mjs) uses, and typescript,
#     which scripts/test.sh type-checks the page's JavaScript with
set -euo pipefail
cd "$(dirname "$0")/.."

say() { printf '\033[1m[setup]\033[0m %s\n' "$*"; }

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi

need_apt=()
command -v chromium >/dev/null || need_apt+=(chromium)
command -v chromedriver >/dev/null || need_apt+=(chromium-driver)
command -v wasm-opt >/dev/null || need_apt+=(binaryen)
# `fuzzynav figure --out F.png` rasterises text with DejaVu Sans, the font
# the renderer measures its labels with (crates/fuzzynav-cli/src/figure.rs).
[ -f /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf ] || need_apt+=(fonts-dejavu-core)
if [ ${#need_apt[@]} -gt 0 ]; then
  say "installing Debian packages: ${need_apt[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${need_apt[@]}" >/dev/null
fi

# wasm-bindgen's CLI must match the library version exactly, or the generated
# glue and the wasm disagree; read the version from the lock file.
wb_version=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$wb_version" ]; then
  say "installing wasm-bindgen-cli $wb_version"
  # No --locked: one of its pinned dependencies is missing from the registry mirror.
  cargo install wasm-bindgen-cli --version "=$wb_version"
fi

if ! command -v wasm-pack >/dev/null; then
  say "installing wasm-pack"
  cargo install wasm-pack --locked
fi

if [ "$(trunk --version 2>/dev/null | awk '{print $2}')" != "0.21.14" ]; then
  say "installing trunk 0.21.14"
  cargo install trunk --version 0.21.14 --locked
fi

if [ -f tests/package.json ]; then
  if [ ! -d tests/node_modules/playwright-core ] || [ tests/package-lock.json -nt tests/node_modules/.package-lock.json ]; then
    say "installing the end-to-end tests' npm packages"
    (cd tests && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error)
  fi
fi
# pyfuzzylite (fuzzylite's Python port) is the third-party engine that
# scripts/third-party-surface.py checks our .fll exports against.
if command -v python3 >/dev/null && ! python3 -c 'import fuzzylite' 2>/dev/null; then
  say "installing pyfuzzylite 8.0.6 (third-party surface check)"
  python3 -m pip install --user --quiet pyfuzzylite==8.0.6 || say "pyfuzzylite could not be installed: the third-party check will be skipped"
fi
# A separate package from the tests' one: these are build tools that every
# `trunk build` runs (scripts/post-build.mjs), wanted also where the e2e
# suite is never run; both ship their binaries inside the npm package.
if [ -f tools/package.json ]; then
  if [ ! -d tools/node_modules/esbuild ] || [ ! -d tools/node_modules/typescript ] || [ tools/package-lock.json -nt tools/node_modules/.package-lock.json ]; then
    say "installing the page's build tools (binaryen, esbuild, typescript)"
    (cd tools && npm ci --no-audit --no-fund --loglevel=error)
  fi
fi
say "toolchain ready"


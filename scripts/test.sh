#!/usr/bin/env bash
# Runs every test of fuzzynav: formatting and lints, the native suites, the
# core's and the step API's wasm suites in headless Chromium, then the page's
# end-to-end tests in headless Chromium against a release build.
# Installs whatever is missing first (scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
export CHROMEDRIVER=/usr/bin/chromedriver

step() { printf '\n\033[1m== %s\033[0m\n' "$*"; }

step "setup"
bash scripts/setup.sh

# The page's pure modules (undo, persist, lesson checks, placement, the tune
# driver) need neither a build nor a browser: first, so they fail in a second.
step "the page's unit tests (web/test)"
node --test web/test/

step "format and lints"
cargo fmt --all --check
cargo clippy --workspace --all-targets --locked -- -D warnings

# The page's document types are generated from the Rust types (ts-rs);
# the committed ones must be what the Rust says now.
step "generated types are current"
gen_dir="$(mktemp -d)"
bash scripts/gen-types.sh "$gen_dir"
if ! diff -r -q "$gen_dir" web/js/types/generated >/dev/null; then
  echo "error: web/js/types/generated differs from the Rust types: run bash scripts/gen-types.sh and commit it" >&2
  diff -r "$gen_dir" web/js/types/generated | head -20 >&2 || true
  exit 1
fi
rm -rf "$gen_dir"

# tsc checks the page's plain JavaScript against its JSDoc, the generated
# types and wasm-bindgen's declarations of the two modules (web/tsconfig.json;
# why: web/README.md, "Types"). The declarations alone are checked again
# without skipLibCheck, so a type name they use that resolves nowhere is an
# error rather than a silent `any`.
step "the page's JavaScript type-checks"
node tools/node_modules/typescript/bin/tsc -p web
node tools/node_modules/typescript/bin/tsc --noEmit --types "" --lib es2023,dom,esnext.disposable \
  --module esnext --moduleResolution bundler --target es2022 web/js/types/wasm-lean.d.ts web/js/types/wasm.d.ts web/js/types/wasm-first.d.ts

step "native tests"
cargo test --workspace --locked

# The fuzz crate is outside the workspace (cargo-fuzz wants nightly to run
# it); compiling it here on stable keeps its targets from rotting unseen.
step "the fuzz targets compile"
cargo check --manifest-path fuzz/Cargo.toml

# One suite, two targets: the core's tests run again compiled to wasm32, in a
# real headless Chromium, and so do the step API's own wasm tests.
for crate in crates/fuzzynav crates/fuzzynav-web; do
  step "wasm tests in headless Chromium: $crate"
  wasm-pack test --headless --chrome --chromedriver "$CHROMEDRIVER" "$crate"
done
# The first-frame module's own Sim methods, in the build that has them (the
# other wasm tests need the document readers it leaves out).
step "wasm tests in headless Chromium: crates/fuzzynav-web, first-frame-only"
wasm-pack test --headless --chrome --chromedriver "$CHROMEDRIVER" crates/fuzzynav-web --test first_frame --no-default-features --features first-frame-only

if [ -f tests/package.json ]; then
  step "release build of the CLI and the page"
  cargo build --release --locked -p fuzzynav-cli
  trunk build --release
  # wasm-bindgen's own declarations of the three modules, as this build
  # emitted them (scripts/post-build.mjs), must be the copies tsc read.
  step "the committed wasm declarations are the build's"
  for m in wasm-lean wasm wasm-first; do
    if ! cmp -s "target/web-types/$m.d.ts" "web/js/types/$m.d.ts"; then
      echo "error: web/js/types/$m.d.ts differs from the build's target/web-types/$m.d.ts: copy it over and commit it" >&2
      exit 1
    fi
  done
  step "exported controllers in a third-party engine (pyfuzzylite)"
  python3 scripts/third-party-surface.py target/release/fuzzynav
  step "the general fuzzy engine against pyfuzzylite (fuzzynav eval)"
  python3 scripts/engine-vs-fuzzylite.py --fuzzynav target/release/fuzzynav --random 40
  # The default tune must hold on fields it never saw: the validation seed
  # and two field distributions drawn by other code (docs/tuner.md). About
  # a minute and a half on 2 cores.
  step "the default tune holds on unseen fields"
  python3 scripts/check-default-tune.py
  step "end-to-end tests in headless Chromium"
  # A test that hangs fails after 5 minutes instead of holding CI to its limit.
  node --test --test-timeout=300000 tests/e2e/
fi

#!/usr/bin/env bash
# Writes the TypeScript declarations of the Rust types the page reads and
# writes (ts-rs, feature `ts`; crates/fuzzynav-web/src/ts.rs) into
# web/js/types/generated, or into DIR:
#
#   bash scripts/gen-types.sh [DIR]
#
# Run it after changing a type that crosses into the page, and commit the
# result: scripts/test.sh fails while the committed files differ.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-web/js/types/generated}"
mkdir -p "$out"
FUZZYNAV_TS_OUT="$(cd "$out" && pwd)" cargo test --quiet --locked -p fuzzynav-web --features ts --lib ts::generated_types

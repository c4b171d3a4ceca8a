#!/usr/bin/env bash
# Runs every test of the project: the Rust workspace (release build, so the
# physics tests run at real speed). Needs only the Rust toolchain; crates
# come from crates.io.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo --version
cargo test --release --workspace

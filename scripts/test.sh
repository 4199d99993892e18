#!/usr/bin/env bash
# Runs every test (the README's test command): installs Debian's chromium first when it is
# missing (tests/suite/replay_browser.rs opens a replay in it), then the workspace tests in release.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v chromium > /dev/null; then
    echo "== installing chromium (tests/suite/replay_browser.rs opens a replay in headless Chromium)"
    SUDO=""
    if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
    $SUDO apt-get update
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y chromium
fi
exec cargo test --workspace --release --locked "$@"

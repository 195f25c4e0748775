#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Sets up, builds and runs the bundled default case; results land in results/settle/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
build/chutewear run cases/settle/case.yaml "$@"

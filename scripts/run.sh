#!/usr/bin/env bash
# Set up, then run the main job: the paper's two studies on the bundled cases, the validation of the
# reactions (examples/validation.toml) and the member design of the proof of concept
# (examples/proof_of_concept.toml), into results/validation/ and results/proof_of_concept/.
# With arguments, the cases to run instead (one output folder each under results/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
if [ $# -eq 0 ]; then
    set -- examples/validation.toml examples/proof_of_concept.toml
fi
exec .venv/bin/hyparshield run "$@" --out results

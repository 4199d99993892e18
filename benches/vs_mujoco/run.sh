#!/usr/bin/env bash
# haul against MuJoCo on the same URDF, same gains, 1 ms step, f64, one thread (issue 14).
# A benchmark, not a test: not run by CI. Run from anywhere in the checkout:
#
#   benches/vs_mujoco/run.sh [--rounds N] [--seconds S] [--no-fast]
#
# 1. a venv under target/vs_mujoco/venv with `pip install mujoco numpy` (once);
# 2. the MuJoCo models from robots/hrp2/hrp2.urdf (build_mjcf.py: stiffness 300 x effort,
#    damping 0.004 x stiffness, armature 1e-3 x effort, half-sitting keyframe);
# 3. haul's `step_cost` example built in release twice: the default build and the opt-in
#    `fast-multibody-dynamics` (skipped with --no-fast);
# 4. compare.py: N interleaved rounds (default 5) of S simulated seconds (default 10) of every
#    scene, haul and MuJoCo; prints a markdown table, also in target/vs_mujoco/table.md, raw
#    numbers in target/vs_mujoco/results.json.
#
# Builds use CARGO_BUILD_JOBS (default 1: the machine is shared).
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
out=$root/target/vs_mujoco
rounds=5
seconds=10
fast=1
while [ $# -gt 0 ]; do
  case $1 in
    --rounds) rounds=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --no-fast) fast=0; shift ;;
    *) echo "usage: $0 [--rounds N] [--seconds S] [--no-fast]" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
venv=$out/venv
if ! "$venv/bin/python" -c 'import mujoco' 2>/dev/null; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet mujoco numpy
fi
"$venv/bin/python" benches/vs_mujoco/build_mjcf.py robots/hrp2/hrp2.urdf "$out/models" >"$out/models.log"

export CARGO_BUILD_JOBS=${CARGO_BUILD_JOBS:-1}
build() { # $1: label, $2...: extra cargo arguments
  local label=$1; shift
  cargo build --quiet --release -p haul-sim --example step_cost "$@"
  cp target/release/examples/step_cost "$out/step_cost_$label"
}
build default
hauls=(--haul "default=$out/step_cost_default")
if [ "$fast" = 1 ]; then
  build fast-multibody-dynamics --features fast-multibody-dynamics
  hauls+=(--haul "fast-multibody-dynamics=$out/step_cost_fast-multibody-dynamics")
fi
# One thread everywhere (rapier is built without its `parallel` feature; MuJoCo's mj_step is
# single-threaded).
export RAYON_NUM_THREADS=1 OMP_NUM_THREADS=1
"$venv/bin/python" benches/vs_mujoco/compare.py --models "$out/models" "${hauls[@]}" \
  --rounds "$rounds" --seconds "$seconds" --out "$out"

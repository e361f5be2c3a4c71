#!/usr/bin/env bash
# Installs the Debian packages throwkit needs to build, test and plot.
# Idempotent: when every package is already present it only checks and exits.
set -euo pipefail

packages=(
  g++ cmake make pkg-config          # toolchain
  libeigen3-dev                      # all linear algebra
  liburdfdom-dev                     # URDF parsing
  liborocos-kdl-dev                  # kinematic chains, FK, Jacobian
  libmujoco-dev                      # physics engine of throw-sim (MuJoCo 2.2 C API)
  libsuitesparse-dev                 # sparse factorizations (product-owner choice)
  libgtest-dev libgmock-dev          # unit tests
  libbenchmark-dev                   # benchmarks
  libglpk-dev                        # independent LP solver, tests only
  clang libclang-rt-14-dev           # libFuzzer target for the file reader
  python3-numpy                      # checks that .npy exports load in NumPy
  gnuplot-nox                        # plotting scripts
  groff-base                         # checks that the generated man pages format cleanly
  slurm-wlm munge                    # the Slurm recipe's test on a real single-node Slurm
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null

#!/usr/bin/env bash
# Sets up a Debian 12 machine for ascent and builds it into build/: installs the Debian packages
# ascent needs (only those missing), configures with CMake and builds. Safe to run again: it then
# only rebuilds what changed.
#   setup.sh                  everything: ascent, the tests, the benchmarks
#   setup.sh --target ascent  only the program (the README's first command: seconds, not minutes)
set -euo pipefail

targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --target) [ $# -ge 2 ] || { echo "setup.sh: --target needs a target name" >&2; exit 2; }
      targets+=(--target "$2"); shift 2 ;;
    *) echo "setup.sh: unknown argument '$1' (usage: setup.sh [--target TARGET]...)" >&2; exit 2 ;;
  esac
done

cd "$(dirname "$0")/.."

# Build: yaml-cpp, CLI11, fmt, NLopt and IPOPT with pkg-config (the optimiser; GoogleTest and
# Google Benchmark come with the base toolchain).
# Tests: the independent YAML 1.2 reader and schema validator, plotting, the independent re-flight
# (scripts/check/reflight.py: scipy), shell linting.
# Throughput: Google Benchmark, valgrind (callgrind's instruction counts), GNU parallel (the sweep recipe).
# locales: the source of the decimal-comma locale that Quantity.ParsingIgnoresTheLocale builds.
packages=(
  cmake g++ libyaml-cpp-dev libcli11-dev libfmt-dev libgtest-dev
  libnlopt-dev coinor-libipopt-dev pkg-config
  python3-ruamel.yaml python3-jsonschema python3-matplotlib python3-scipy locales
  libbenchmark-dev valgrind parallel shellcheck
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" "${targets[@]}"

#!/usr/bin/env bash
# Sets up a Debian 12 machine for ascent and builds it into build/: installs the Debian packages
# ascent needs (only those missing), configures with CMake and builds. Safe to run again: it then
# only rebuilds what changed.
set -euo pipefail

cd "$(dirname "$0")/.."

# Build: yaml-cpp, CLI11, fmt (GoogleTest and Google Benchmark come with the base toolchain).
# Tests: the independent YAML 1.2 reader and schema validator, plotting, shell linting.
# Throughput: Google Benchmark, valgrind (callgrind's instruction counts), GNU parallel (the sweep recipe).
packages=(
  cmake g++ libyaml-cpp-dev libcli11-dev libfmt-dev libgtest-dev
  python3-ruamel.yaml python3-jsonschema python3-matplotlib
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
cmake --build build -j"$(nproc)"

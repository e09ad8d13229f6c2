#!/usr/bin/env bash
# Sets up a Debian 12 machine for ascent and builds it into build/: installs the Debian packages
# ascent needs (only those missing), configures with CMake and builds. Safe to run again: it then
# only rebuilds what changed.
#   setup.sh                  everything: ascent, the tests, the benchmarks
#   setup.sh --target ascent  only the program: its packages alone, no test suite configured (the
#                             README's first command)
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

# What the program needs to build and run: yaml-cpp, CLI11, fmt, NLopt and IPOPT (found with
# pkg-config), and the compiler and CMake. `--target ascent` installs only these.
program_packages=(
  cmake g++ pkg-config libyaml-cpp-dev libcli11-dev libfmt-dev libnlopt-dev coinor-libipopt-dev
)
# What the test suite adds: GoogleTest; the independent YAML 1.2 reader and schema validator,
# plotting, the independent re-flight (scripts/check/reflight.py: scipy), shell linting;
# locales, the source of the decimal-comma locale that Quantity.ParsingIgnoresTheLocale builds.
# Throughput: Google Benchmark, valgrind (callgrind's instruction counts), GNU parallel (the
# sweep recipe).
test_packages=(
  libgtest-dev python3-ruamel.yaml python3-jsonschema python3-matplotlib python3-scipy locales
  libbenchmark-dev valgrind parallel shellcheck
)

program_only=false
[ "${targets[*]}" = "--target ascent" ] && program_only=true
packages=("${program_packages[@]}")
$program_only || packages+=("${test_packages[@]}")

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]} (apt-get)" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "setup: every package is installed" >&2
fi

# The test suite is configured only when it is built, so the program alone needs no GoogleTest.
testing=ON
$program_only && testing=OFF
echo "setup: configuring build/ (Release, BUILD_TESTING=$testing)" >&2
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING="$testing" >/dev/null
if $program_only; then
  echo "setup: building build/ascent on $(nproc) cores" >&2
else
  echo "setup: building ascent, the tests and the benchmarks on $(nproc) cores" >&2
fi
cmake --build build -j"$(nproc)" "${targets[@]}"
echo "setup: done" >&2

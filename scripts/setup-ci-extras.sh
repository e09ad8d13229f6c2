#!/usr/bin/env bash
# The extra packages of CI's second build (.ci/run): clang and its runtime libraries, for
# libFuzzer (tests/fuzz) and the sanitizers. Not needed to build ascent or run its suite
# (scripts/setup.sh does that), so not in setup.sh's list. Installs only what is missing; safe to
# run again. Exits 0 even when the packages cannot be had: .ci/run then builds the sanitizer
# build with g++ and skips the fuzz pass, saying so.
set -uo pipefail

packages=(clang-14 libclang-rt-14-dev)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup-ci-extras: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq &&
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" \
      >/dev/null ||
    echo "setup-ci-extras: could not install ${missing[*]}; no fuzz pass" >&2
fi
exit 0

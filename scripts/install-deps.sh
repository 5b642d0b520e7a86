#!/usr/bin/env bash
# Installs the Debian 12 packages uuvtrack needs. Idempotent: apt-get update once,
# then apt-get install -y of the list below. Nothing is fetched from anywhere else.
set -euo pipefail

packages=(
  build-essential cmake
  libeigen3-dev          # the library's only dependency
  catch2                 # tests (Catch2 2.13)
  nlohmann-json3-dev     # tests read ../shared/reference/*.json; the simulator writes summary.json
  libsundials-dev        # simulator: CVODE
  libyaml-cpp-dev        # simulator: scenario files
  libcli11-dev           # simulator: command line
  python3 python3-matplotlib  # plots and the README results table
)

if [ "$(id -u)" -ne 0 ]; then
  sudo=sudo
else
  sudo=
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update
$sudo apt-get install -y --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs the Debian bookworm packages ompl_manip needs, only those that are missing.
# Usage: scripts/install_deps.sh   (nodejs + npm bundle three.js into the HTML replay at build time; chromium runs
# the replay's browser test; libasan8, libubsan1, libtsan2 are gcc's sanitizer runtimes and clang,
# libclang-rt-14-dev (libFuzzer) and llvm (llvm-symbolizer) build and run the fuzz targets of scripts/ci_fuzz.sh;
# an accepted legacy flag --viewer changes nothing)
set -euo pipefail
pkgs=(build-essential cmake pkg-config
      libompl-dev ompl-demos libfcl-dev libccd-dev liburdfdom-dev liburdfdom-headers-dev libtinyxml2-dev
      libeigen3-dev libboost-filesystem-dev libboost-system-dev libboost-serialization-dev
      libboost-program-options-dev libboost-thread-dev
      libassimp-dev libqhull-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
      libgtest-dev libbenchmark-dev clang-format graphviz python3 python3-matplotlib
      nodejs chromium
      libasan8 libubsan1 libtsan2 clang libclang-rt-14-dev llvm)
# Debian's npm, unless an npm is already there (a nodejs from another source ships its own and conflicts with it).
command -v npm >/dev/null 2>&1 || pkgs+=(npm)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "[install_deps] installing: ${missing[*]}"
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
else
  echo "[install_deps] all packages present"
fi

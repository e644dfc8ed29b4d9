#!/usr/bin/env bash
# Installs every Debian package climbmpc needs to build, test and run.
# Safe to run again: it does nothing when everything is already there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev            # fixed-size linear algebra in the solvers
  coinor-libipopt-dev      # Ipopt (interior-point NLP backend)
  libnlopt-cxx-dev         # NLopt (single-shooting backend)
  libsundials-dev          # CVODE/CVODES (plant and sensitivity integration)
  libosmesa6-dev           # off-screen OpenGL for climb images
  libpng-dev               # PNG output
  libfreetype-dev          # text in climb images (FreeType)
  fonts-dejavu-core        # the font of climb images (DejaVu Sans)
  libgif-dev               # animated GIF of a climb (giflib)
  libyaml-cpp-dev          # robot, wall and sweep files
  libxxhash-dev            # XXH3-64 content hashes of walls and run ids
  libcli11-dev             # command lines
  libfmt-dev               # formatting
  nlohmann-json3-dev       # meta.json
  libcsv-dev               # CSV results (quoting writer, parser for --resume and reports)
  libplplot-dev            # report plots (PLplot's C++ binding, its built-in svg device)
  libxml2-dev              # tests: libxml2's HTML parser checks report.html and compare.html
  libgtest-dev libgmock-dev  # tests
  clang libclang-rt-14-dev # tests: libFuzzer (clang's) for the fuzz targets of the file readers (scripts/fuzz.sh)
  libbenchmark-dev         # benchmark programs
)
# Not installed here, used by hand while writing the reports: chromium (headless
# screenshots of report.html), python3-scipy (reference values of the Mann-Whitney test).

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
